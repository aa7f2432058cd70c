// GLFW's key codes onto the project's keys (app/core/key.h): the one place the window's controls meet
// GLFW_KEY_*.
#pragma once

#include <optional>

#include "app/core/key.h"

namespace qs::app {

// The Key for GLFW key code `glfw_key`, or nullopt for a key the window does not act on.
std::optional<Key> key_from_glfw(int glfw_key);

}  // namespace qs::app
