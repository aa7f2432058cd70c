#include "app/core/clip_menu.h"

#include <optional>
#include <utility>

#include "app/core/bundled_clips.h"

namespace qs::app {

std::string current_clip_name(const LiveKeyframes& keys) {
  const std::optional<BundledClip> c = bundled_clip_of(keys.path());
  return c ? c->name : "";
}

bool open_requested_clip(LiveKeyframes& keys, WindowState& state) {
  const std::string name = std::exchange(state.want_clip, std::string());
  const std::optional<BundledClip> clip = find_bundled_clip(name);
  if (!clip) return false;
  if (keys.dirty()) {
    state.status = "clip " + name + " not opened: " + keys.path().filename().string() +
                   " has unsaved edits (Save them first)";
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
  report.clip = {keys.path().string(), keys.save_path().string(), keys.clip().size(),
                 keys.clip().start_time(), keys.clip().end_time()};
}

}  // namespace qs::app
