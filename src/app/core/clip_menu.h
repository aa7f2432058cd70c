// The Clips menu's action (the Keyframes panel's and the lab panel's combo, the N key and the script
// hook's F:clip=NAME): a bundled
// demonstration clip becomes the live clip through the same LiveKeyframes the watcher reloads and the
// table edits, so the editor then edits it and Save writes a user copy, never the installed file.
#pragma once

#include <string>

#include "app/core/live_keyframes.h"
#include "app/core/window_report.h"
#include "app/core/window_state.h"

namespace qs::app {

// The name of the bundled clip that keys.path() is, or "" for any other file (the combo's preview).
std::string current_clip_name(const LiveKeyframes& keys);

// The bundled clip after `current` in the menu's order, wrapping around; the first one for "" or any
// other name (the N key).
std::string next_clip_name(const std::string& current);

// Once per frame: opens state.want_clip (a bundled clip's name; "" does nothing, and it is cleared; the
// N key's state.want_next_clip asks for next_clip_name), the clock starting the new clip at its start,
// with its save path set to the user copy (user_copy_of) and the status line saying so. With unsaved
// edits it opens nothing but the Save / Discard / Cancel prompt (quit_prompt.h's ask_before_clip), whose
// Save or Discard asks for the clip again (then it opens: saved, or over the discarded edits). A file
// that cannot be loaded is refused (the status line says why) and the old clip keeps playing.
// Returns true when it opened the clip.
bool open_requested_clip(LiveKeyframes& keys, WindowState& state);

// The report's "clip": keys.path(), keys.save_path(), the clip's key count and time range.
void report_clip(WindowReport& report, const LiveKeyframes& keys);

}  // namespace qs::app
