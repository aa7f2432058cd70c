// The keyframes file as the window plays and edits it: the watcher that sees it change on disk, the
// "Reload / Keep mine" conflict while the table holds unsaved edits, each reload attempt (logged and
// added to the run report) and the clock following every new clip, from a reload or an edit. Pure logic
// over LiveKeyframes and WindowState, unit-tested without a window; the overlay's table edits the same
// LiveKeyframes and reads the same watcher.
#pragma once

#include <chrono>
#include <cstdint>
#include <cstdio>

#include "app/core/file_watcher.h"
#include "app/core/live_keyframes.h"
#include "app/core/window_report.h"
#include "app/core/window_state.h"

namespace qs::app {

class EditorSession {
 public:
  // Watches keys.path() (every `interval`, on the clock `now`); `log` gets a line per reload attempt.
  explicit EditorSession(LiveKeyframes& keys, std::FILE* log = stderr,
                         std::chrono::milliseconds interval = kWatchInterval,
                         FileWatcher::TimeSource now = FileWatcher::Clock::now);

  // Once per frame, before the overlay, `frame` frames presented: follows a save to another file (the
  // user copy) with the watcher; a change on disk while keys have unsaved edits sets
  // state.disk_conflict and the status line instead of reloading (the edits are never dropped
  // silently); a change without edits, or state.want_reload (Reload chosen), reloads and appends the
  // attempt to report.reloads or report.rejections. Returns true when it appended to the report.
  bool poll(WindowState& state, std::uint64_t frame, WindowReport& report);
  // After poll (and a snapshot of the report it changed): when the clip changed since the last call, by
  // a reload or an edit in the table, state.clock follows it (window_state.h's follow_clip).
  void follow_clip(WindowState& state);

  LiveKeyframes& keys() { return keys_; }
  FileWatcher& watcher() { return watcher_; }

 private:
  void reload(const WindowState& state, std::uint64_t frame, WindowReport& report);

  LiveKeyframes& keys_;
  std::FILE* log_;
  std::chrono::milliseconds interval_;
  FileWatcher::TimeSource now_;
  FileWatcher watcher_;
  std::uint64_t generation_;  // the clip generation the clock follows
};

}  // namespace qs::app
