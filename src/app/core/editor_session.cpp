#include "app/core/editor_session.h"

#include <string>
#include <utility>

#include "app/core/key_field.h"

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

void EditorSession::act(WindowState& state) {
  if (state.want_undo) {
    state.want_undo = false;
    state.status =
        keys_.undo() ? "undo (" + std::to_string(keys_.undo_depth()) + " more)" : "nothing to undo";
  }
  if (state.want_redo) {
    state.want_redo = false;
    state.status =
        keys_.redo() ? "redo (" + std::to_string(keys_.redo_depth()) + " more)" : "nothing to redo";
  }
  for (const FieldRequest& f : state.field_edits) apply_field_edit(state, f);
  state.field_edits.clear();
  if (state.want_save) {
    state.want_save = false;
    save(state);
  }
  if (state.quit.save_then_quit) quit_saved(state, save(state));
  state.unsaved_edits = keys_.dirty();
  if (keys_.error() != error_seen_) {  // a new problem: a "saved ..." from before it is stale
    error_seen_ = keys_.error();
    if (!error_seen_.empty() && state.status.rfind("saved ", 0) == 0) state.status.clear();
  }
}

bool EditorSession::save(WindowState& state) {
  const bool copy = keys_.save_path() != keys_.path();
  if (!keys_.save()) {
    state.status = keys_.error();
    return false;
  }
  if (watcher_.path() == keys_.path()) watcher_.rebaseline();  // our own write is not a reload
  state.status = "saved " + keys_.path().string();
  if (copy)
    state.status +=
        " (a copy: the bundled file is never rewritten; it is watched from now on, and --keyframes " +
        keys_.path().string() + " opens it next time)";
  return true;
}

void EditorSession::report(const WindowState& state, WindowReport& report) const {
  report.exit_reason = exit_reason_name(state.quit.reason);
  report.unsaved_edits = keys_.dirty();
  report.prompts = state.quit.prompts;
  report.undo = {keys_.undo_depth(), keys_.undone(), keys_.redone()};
}

void EditorSession::apply_field_edit(WindowState& state, const FieldRequest& f) {
  const auto i = static_cast<std::size_t>(f.key);
  if (f.key < 0 || i >= keys_.rows().size()) {
    state.status = "edit: there is no key " + std::to_string(f.key);
    if (log_) std::fprintf(log_, "window: %s\n", state.status.c_str());
    return;
  }
  KeyRow row = keys_.rows()[i];
  const math::Quat q = i < keys_.keys().size() ? keys_.keys()[i].rotation : math::Quat{};
  if (set_key_field(row, q, f.field, f.value)) keys_.edit(i, row);
  state.selected_key = f.key;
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
