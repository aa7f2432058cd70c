// The keys the window acts on, as the project's own names: the controls (key_actions.h) and the script
// hook (window_script.h) use these, so app/core needs no GLFW. window/glfw_keys.h maps GLFW's key codes
// onto them; a key without a name here does nothing.
#pragma once

#include <optional>
#include <string_view>

namespace qs::app {

enum class Key {
  kEscape,
  kTab,
  kSpace,
  kHome,
  kLeft,
  kRight,
  kLeftBracket,   // [
  kRightBracket,  // ]
  kF2,
  kF12,
  kC,
  kI,
  kM,
  kR,
  kV,
  kK,
  kN,  // the next bundled clip (the Clips menu)
  kL,  // LBS | DQS side by side (--compare-skin)
  // Chords: a key with modifiers, named with '+' ("Ctrl+Shift+Z").
  kCtrlZ,       // undo
  kCtrlShiftZ,  // redo
  kCtrlY,       // redo
  kCtrlS,       // save
};

// The name the script hook uses for `k` ("Escape", "Tab", "Space", "Home", "Left", "Right", "[", "]",
// "F2", "F12", "C", "I", "M", "R", "V", "K", "N", "L", "Ctrl+Z", "Ctrl+Shift+Z", "Ctrl+Y", "Ctrl+S"), and the
// key of such a name (nullopt for any other string).
const char* key_name(Key k);
std::optional<Key> key_from_name(std::string_view name);

}  // namespace qs::app
