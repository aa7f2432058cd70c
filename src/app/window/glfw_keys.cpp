#include "app/window/glfw_keys.h"

#include <GLFW/glfw3.h>

namespace qs::app {

std::optional<Key> key_from_glfw(int glfw_key) {
  switch (glfw_key) {
    case GLFW_KEY_ESCAPE:
      return Key::kEscape;
    case GLFW_KEY_TAB:
      return Key::kTab;
    case GLFW_KEY_SPACE:
      return Key::kSpace;
    case GLFW_KEY_HOME:
      return Key::kHome;
    case GLFW_KEY_LEFT:
      return Key::kLeft;
    case GLFW_KEY_RIGHT:
      return Key::kRight;
    case GLFW_KEY_LEFT_BRACKET:
      return Key::kLeftBracket;
    case GLFW_KEY_RIGHT_BRACKET:
      return Key::kRightBracket;
    case GLFW_KEY_F2:
      return Key::kF2;
    case GLFW_KEY_F12:
      return Key::kF12;
    case GLFW_KEY_C:
      return Key::kC;
    case GLFW_KEY_I:
      return Key::kI;
    case GLFW_KEY_M:
      return Key::kM;
    case GLFW_KEY_R:
      return Key::kR;
    case GLFW_KEY_V:
      return Key::kV;
    case GLFW_KEY_K:
      return Key::kK;
    default:
      return std::nullopt;
  }
}

}  // namespace qs::app
