// The Clips menu's action (the lab panel's combo and the script hook's F:clip=NAME): a bundled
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

// Once per frame: opens state.want_clip (a bundled clip's name; "" does nothing, and it is cleared), the
// clock starting the new clip at its start, with its save path set to the user copy (user_copy_of) and
// the status line saying so. Refused while the table has unsaved edits (the status line says to save
// them first) or when the file cannot be loaded (the status line says why); the old clip keeps playing.
// Returns true when it opened the clip.
bool open_requested_clip(LiveKeyframes& keys, WindowState& state);

// The report's "clip": keys.path(), keys.save_path(), the clip's key count and time range.
void report_clip(WindowReport& report, const LiveKeyframes& keys);

}  // namespace qs::app
