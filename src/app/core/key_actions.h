// What each key does, in one place: real key presses and the script hook's key= steps both come here,
// and the overlay's buttons call the same WindowState helpers, so all three do exactly the same thing.
#pragma once

#include "app/core/camera.h"
#include "app/core/key.h"
#include "app/core/window_state.h"

namespace qs::app {

// Esc quit, Space pause, [ ] speed, <- -> step, Home restart, R camera back to the start, C compare,
// F2 MSAA, F12 screenshot, M motion path, I interactive mode, Tab panels. Requests that need the GPU
// (F2, F12) or end the run (Esc) only set the state's want_* flag; the loop acts on it.
void apply_key(Key k, WindowState& state, CameraController& camera);

}  // namespace qs::app
