#include "app/core/editor_session.h"

#include <utility>

namespace qs::app {

EditorSession::EditorSession(LiveKeyframes& keys, std::FILE* log, std::chrono::milliseconds interval,
                             FileWatcher::TimeSource now)
    : keys_(keys),
      log_(log),
      interval_(interval),
      now_(std::move(now)),
      watcher_(keys.path(), interval_, now_),
      generation_(keys.generation()) {}

bool EditorSession::poll(WindowState& state, std::uint64_t frame, WindowReport& report) {
  if (watcher_.path() != keys_.path())
    watcher_ = FileWatcher(keys_.path(), interval_, now_);  // saved to the user copy
  const bool changed = watcher_.poll();
  if (changed && keys_.dirty()) {  // never drop the user's edits silently: they choose in the overlay
    state.disk_conflict = true;
    state.status =
        "file changed on disk - Reload / Keep mine (your unsaved table edits are kept until you "
        "choose)";
  }
  const bool reload_now = state.want_reload || (changed && !state.disk_conflict);
  if (reload_now) {
    state.want_reload = state.disk_conflict = false;
    reload(state, frame, report);
  }
  return reload_now;
}

void EditorSession::follow_clip(WindowState& state) {
  if (keys_.generation() == generation_) return;
  generation_ = keys_.generation();
  qs::app::follow_clip(state, keys_.clip());
}

void EditorSession::reload(const WindowState& state, std::uint64_t frame, WindowReport& report) {
  const bool accepted = keys_.reload();
  if (log_)
    std::fprintf(log_, "window: frame %llu, animation time %.3f s, playing %zu keys\n",
                 static_cast<unsigned long long>(frame), static_cast<double>(state.clock.time()),
                 keys_.clip().size());
  WindowReport::Reload r{frame, state.clock.time(), keys_.clip().size(), {}};
  if (!accepted) r.errors = keys_.rejection();
  (accepted ? report.reloads : report.rejections).push_back(std::move(r));
}

}  // namespace qs::app
