// What each key does, in one place: real key presses and the script hook's key= steps both come here,
// and the overlay's buttons call the same WindowState helpers, so all three do exactly the same thing.
#pragma once

#include "app/core/camera.h"
#include "app/core/key.h"
#include "app/core/window_state.h"

namespace qs::app {

// Esc (quit_prompt.h's escape: the prompt's Cancel, close a popup, or quit, asking first while edits are
// unsaved), Space pause, [ ] speed, <- -> step, Home restart, R camera back to the start, C compare,
// F2 MSAA, F12 screenshot, M motion path, I interactive mode, Tab panels, Ctrl+Z undo, Ctrl+Shift+Z and
// Ctrl+Y redo, Ctrl+S save. Requests that need the GPU (F2, F12), the keyframes (undo, redo, save) or end
// the run only set the state's want_* flag or quit state; the loop and the editor act on them.
void apply_key(Key k, WindowState& state, CameraController& camera);

}  // namespace qs::app
