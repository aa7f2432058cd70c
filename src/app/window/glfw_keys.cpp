#include "app/window/glfw_keys.h"

#include <array>
#include <utility>

#include <GLFW/glfw3.h>

namespace qs::app {

namespace {
// The plain keys: one GLFW code each, whatever the modifiers.
constexpr std::array<std::pair<int, Key>, 18> kPlain = {{{GLFW_KEY_ESCAPE, Key::kEscape},
                                                         {GLFW_KEY_TAB, Key::kTab},
                                                         {GLFW_KEY_SPACE, Key::kSpace},
                                                         {GLFW_KEY_HOME, Key::kHome},
                                                         {GLFW_KEY_LEFT, Key::kLeft},
                                                         {GLFW_KEY_RIGHT, Key::kRight},
                                                         {GLFW_KEY_LEFT_BRACKET, Key::kLeftBracket},
                                                         {GLFW_KEY_RIGHT_BRACKET, Key::kRightBracket},
                                                         {GLFW_KEY_F2, Key::kF2},
                                                         {GLFW_KEY_F12, Key::kF12},
                                                         {GLFW_KEY_C, Key::kC},
                                                         {GLFW_KEY_I, Key::kI},
                                                         {GLFW_KEY_M, Key::kM},
                                                         {GLFW_KEY_R, Key::kR},
                                                         {GLFW_KEY_V, Key::kV},
                                                         {GLFW_KEY_K, Key::kK},
                                                         {GLFW_KEY_N, Key::kN},
                                                         {GLFW_KEY_L, Key::kL}}};
}  // namespace

std::optional<Key> key_from_glfw(int glfw_key, int mods) {
  const bool ctrl = (mods & GLFW_MOD_CONTROL) != 0, shift = (mods & GLFW_MOD_SHIFT) != 0;
  if (ctrl && glfw_key == GLFW_KEY_Z) return shift ? Key::kCtrlShiftZ : Key::kCtrlZ;
  if (ctrl && glfw_key == GLFW_KEY_Y) return Key::kCtrlY;
  if (ctrl && glfw_key == GLFW_KEY_S) return Key::kCtrlS;
  for (const auto& [code, key] : kPlain)
    if (code == glfw_key) return key;
  return std::nullopt;
}

GlfwChord glfw_chord(Key k) {
  switch (k) {
    case Key::kCtrlZ:
      return {GLFW_KEY_Z, GLFW_MOD_CONTROL};
    case Key::kCtrlShiftZ:
      return {GLFW_KEY_Z, GLFW_MOD_CONTROL | GLFW_MOD_SHIFT};
    case Key::kCtrlY:
      return {GLFW_KEY_Y, GLFW_MOD_CONTROL};
    case Key::kCtrlS:
      return {GLFW_KEY_S, GLFW_MOD_CONTROL};
    default:
      break;
  }
  for (const auto& [code, key] : kPlain)
    if (key == k) return {code, 0};
  return {GLFW_KEY_UNKNOWN, 0};
}

}  // namespace qs::app
