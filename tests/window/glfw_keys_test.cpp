// GLFW's key codes onto the project's keys (app/window/glfw_keys.h): every key the window acts on, and
// nothing for the others (no window: a pure table).
#include <GLFW/glfw3.h>
#include <gtest/gtest.h>

#include "app/window/glfw_keys.h"

namespace {

using qs::app::Key;

TEST(GlfwKeys, EveryControlKey) {
  const std::pair<int, Key> expected[] = {{GLFW_KEY_ESCAPE, Key::kEscape},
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
                                          {GLFW_KEY_L, Key::kL}};
  for (const auto& [code, key] : expected) {
    EXPECT_EQ(qs::app::key_from_glfw(code), key) << code;
    EXPECT_EQ(qs::app::key_from_glfw(code, GLFW_MOD_CONTROL), key) << code;  // modifiers ignored
    EXPECT_EQ(qs::app::glfw_chord(key).key, code);
    EXPECT_EQ(qs::app::glfw_chord(key).mods, 0);
  }
}

TEST(GlfwKeys, ChordsNeedCtrlAndRoundTrip) {
  const int ctrl = GLFW_MOD_CONTROL, shift = GLFW_MOD_SHIFT;
  EXPECT_EQ(qs::app::key_from_glfw(GLFW_KEY_Z, ctrl), Key::kCtrlZ);
  EXPECT_EQ(qs::app::key_from_glfw(GLFW_KEY_Z, ctrl | shift), Key::kCtrlShiftZ);
  EXPECT_EQ(qs::app::key_from_glfw(GLFW_KEY_Y, ctrl), Key::kCtrlY);
  EXPECT_EQ(qs::app::key_from_glfw(GLFW_KEY_S, ctrl), Key::kCtrlS);
  EXPECT_EQ(qs::app::key_from_glfw(GLFW_KEY_S, ctrl | GLFW_MOD_ALT), Key::kCtrlS);
  for (int code : {GLFW_KEY_Z, GLFW_KEY_Y, GLFW_KEY_S})
    for (int mods : {0, shift, GLFW_MOD_ALT}) EXPECT_FALSE(qs::app::key_from_glfw(code, mods)) << code;
  for (Key k : {Key::kCtrlZ, Key::kCtrlShiftZ, Key::kCtrlY, Key::kCtrlS}) {
    const qs::app::GlfwChord c = qs::app::glfw_chord(k);
    EXPECT_EQ(qs::app::key_from_glfw(c.key, c.mods), k) << qs::app::key_name(k);
  }
}

TEST(GlfwKeys, OtherKeysDoNothing) {
  // W/A/S/D move the camera through held-key timing, not presses; the rest have no action.
  for (int code : {GLFW_KEY_W, GLFW_KEY_A, GLFW_KEY_S, GLFW_KEY_D, GLFW_KEY_Q, GLFW_KEY_F1, GLFW_KEY_ENTER,
                   GLFW_KEY_UNKNOWN})
    EXPECT_FALSE(qs::app::key_from_glfw(code).has_value()) << code;
}

}  // namespace
