#include "app/core/key.h"

#include <array>
#include <utility>

namespace qs::app {

namespace {
constexpr std::array<std::pair<Key, const char*>, 22> kNames = {
    {{Key::kEscape, "Escape"}, {Key::kTab, "Tab"},
     {Key::kSpace, "Space"},   {Key::kHome, "Home"},
     {Key::kLeft, "Left"},     {Key::kRight, "Right"},
     {Key::kLeftBracket, "["}, {Key::kRightBracket, "]"},
     {Key::kF2, "F2"},         {Key::kF12, "F12"},
     {Key::kC, "C"},           {Key::kI, "I"},
     {Key::kM, "M"},           {Key::kR, "R"},
     {Key::kV, "V"},           {Key::kK, "K"},
     {Key::kN, "N"},           {Key::kL, "L"},
     {Key::kCtrlZ, "Ctrl+Z"},  {Key::kCtrlShiftZ, "Ctrl+Shift+Z"},
     {Key::kCtrlY, "Ctrl+Y"},  {Key::kCtrlS, "Ctrl+S"}}};
}  // namespace

const char* key_name(Key k) {
  for (const auto& [key, name] : kNames)
    if (key == k) return name;
  return "";
}

std::optional<Key> key_from_name(std::string_view name) {
  for (const auto& [key, n] : kNames)
    if (name == n) return key;
  return std::nullopt;
}

}  // namespace qs::app
