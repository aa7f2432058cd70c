#include "app/core/clip_menu.h"

#include <cstddef>
#include <optional>
#include <span>
#include <utility>

#include "app/core/bundled_clips.h"

namespace qs::app {

std::string current_clip_name(const LiveKeyframes& keys) {
  const std::optional<BundledClip> c = bundled_clip_of(keys.path());
  return c ? c->name : "";
}

std::string next_clip_name(const std::string& current) {
  const std::span<const BundledClip> all = bundled_clips();
  for (std::size_t i = 0; i < all.size(); ++i)
    if (current == all[i].name) return all[(i + 1) % all.size()].name;
  return all.front().name;
}

bool open_requested_clip(LiveKeyframes& keys, WindowState& state) {
  if (std::exchange(state.want_next_clip, false)) state.want_clip = next_clip_name(current_clip_name(keys));
  const std::string name = std::exchange(state.want_clip, std::string());
  const bool discard = std::exchange(state.quit.discard_edits, false);
  const std::optional<BundledClip> clip = find_bundled_clip(name);
  if (!clip) return false;
  if (keys.dirty() && !discard) {
    ask_before_clip(state, clip->name);  // Save / Discard / Cancel: nothing is lost
    return false;
  }
  if (!keys.open(bundled_clip_path(clip->name))) {
    state.status = "clip " + name + " not opened: " + keys.error();
    return false;
  }
  keys.set_save_path(user_copy_of(*clip));
  follow_clip(state, keys.clip());
  state.clock.seek(keys.clip().start_time());
  state.selected_key = 0;
  state.status = "clip " + name + ": " + clip->what + " (Save writes " + keys.save_path().string() + ")";
  return true;
}

void report_clip(WindowReport& report, const LiveKeyframes& keys) {
  report.clip.path = keys.path().string();
  report.clip.save_path = keys.save_path().string();
  report.clip.keys = keys.clip().size();
  report.clip.start = keys.clip().start_time();
  report.clip.end = keys.clip().end_time();
}

}  // namespace qs::app
