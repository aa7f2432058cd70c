// GLFW's key codes onto the project's keys (app/core/key.h) and back: the one place the window's
// controls meet GLFW_KEY_*.
#pragma once

#include <optional>

#include "app/core/key.h"

namespace qs::app {

// The Key for GLFW key code `glfw_key` with modifier bits `mods` (GLFW_MOD_*), or nullopt for a key the
// window does not act on. Z, Y and S act only with Ctrl (the chords); the other keys ignore modifiers.
std::optional<Key> key_from_glfw(int glfw_key, int mods = 0);

// The GLFW key code and modifiers that make `k` (the script hook's key presses are sent as these).
struct GlfwChord {
  int key = 0;
  int mods = 0;
};
GlfwChord glfw_chord(Key k);

}  // namespace qs::app
