// The keyframes file as the window plays and edits it: the watcher that sees it change on disk, the
// "Reload / Keep mine" conflict while the table holds unsaved edits, each reload attempt (logged and
// added to the run report), the clock following every new clip, from a reload or an edit, and the
// editor's requests from the keys, buttons, prompt and script hook (undo, redo, save, scripted edits). Pure
// logic over LiveKeyframes and WindowState, unit-tested without a window; the overlay's table edits the same
// LiveKeyframes and reads the same watcher.
#pragma once

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <string>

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

  // Once per frame, after the keys and before the overlay: acts on state.want_undo / want_redo /
  // want_save, the prompt's Save (quit.save_then_quit: written, the run ends; refused, it goes on) and
  // the script's field_edits (each as if typed and confirmed: one undo step); the status line says what
  // happened. Then state.unsaved_edits follows keys.dirty(), and a new problem in keys.error() clears a
  // "saved ..." status (the strip shows the problem instead).
  void act(WindowState& state);
  // Save (Ctrl+S, the Save button, the prompt): writes the keys; true when written. The status line gets
  // "saved FILE" or the rule that refused the save (also on the log, by LiveKeyframes), so a stale
  // "saved ..." never stays next to a refused save.
  bool save(WindowState& state);

  // The report's editor fields: unsaved_edits, prompts, undo, and exit_reason once the run ends.
  void report(const WindowState& state, WindowReport& report) const;

  LiveKeyframes& keys() { return keys_; }
  FileWatcher& watcher() { return watcher_; }

 private:
  void reload(const WindowState& state, std::uint64_t frame, WindowReport& report);
  void apply_field_edit(WindowState& state, const FieldRequest& f);

  LiveKeyframes& keys_;
  std::FILE* log_;
  std::chrono::milliseconds interval_;
  FileWatcher::TimeSource now_;
  FileWatcher watcher_;
  std::uint64_t generation_;  // the clip generation the clock follows
  std::string error_seen_;    // keys_.error() at the last act()
};

}  // namespace qs::app
