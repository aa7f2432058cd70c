// The keys (app/core/key.h): the script hook's names, and what each key does to the window's state
// (app/core/key_actions.h) — the same handler real presses and key= steps go through.
#include <string>

#include <gtest/gtest.h>

#include "app/core/camera.h"
#include "app/core/key.h"
#include "app/core/key_actions.h"
#include "app/core/window_state.h"

namespace {

using qs::app::Key;
using qs::app::WindowState;

WindowState paused_at(float t) {
  WindowState s;
  s.clock = qs::anim::PlaybackClock(0.0f, 8.0f, true);
  s.clock.seek(t);
  s.clock.set_paused(true);
  return s;
}

TEST(Keys, NamesRoundTripAndUnknownNamesAreRejected) {
  const char* names[] = {"Escape", "Tab",    "Space",        "Home",   "Left",  "Right", "[",
                         "]",      "F2",     "F12",          "C",      "I",     "M",     "R",
                         "V",      "Ctrl+Z", "Ctrl+Shift+Z", "Ctrl+Y", "Ctrl+S"};
  for (const char* n : names) {
    const auto k = qs::app::key_from_name(n);
    ASSERT_TRUE(k.has_value()) << n;
    EXPECT_EQ(std::string(qs::app::key_name(*k)), n);
  }
  EXPECT_EQ(qs::app::key_from_name("["), Key::kLeftBracket);
  EXPECT_EQ(qs::app::key_from_name("F12"), Key::kF12);
  for (const char* bad :
       {"", "Q", "esc", "f2", "W", "F1", "Ctrl+", "Ctrl+Q", "ctrl+z", "Shift+Ctrl+Z", "Ctrl+Z+"})
    EXPECT_FALSE(qs::app::key_from_name(bad)) << bad;
}

TEST(KeyActions, RequestsOnlySetTheirFlags) {
  WindowState s = paused_at(1.0f);
  qs::app::CameraController cam;
  qs::app::apply_key(Key::kF2, s, cam);
  EXPECT_TRUE(s.want_msaa_change);
  EXPECT_FALSE(s.want_screenshot);
  qs::app::apply_key(Key::kF12, s, cam);
  EXPECT_TRUE(s.want_screenshot);
  EXPECT_FALSE(s.want_quit);
  qs::app::apply_key(Key::kEscape, s, cam);
  EXPECT_TRUE(s.want_quit);
  EXPECT_FLOAT_EQ(s.clock.time(), 1.0f);  // none of them touched the clock
}

TEST(KeyActions, VCyclesTheTablesRotationDisplay) {
  WindowState s = paused_at(1.0f);
  qs::app::CameraController cam;
  using qs::app::RotationDisplay;
  EXPECT_EQ(s.rotation_display, RotationDisplay::AxisAngle);  // as the table was before issue 21
  qs::app::apply_key(Key::kV, s, cam);
  EXPECT_EQ(s.rotation_display, RotationDisplay::Quaternion);
  qs::app::apply_key(Key::kV, s, cam);
  EXPECT_EQ(s.rotation_display, RotationDisplay::Euler);
  qs::app::apply_key(Key::kV, s, cam);
  EXPECT_EQ(s.rotation_display, RotationDisplay::AxisAngle);
}

TEST(KeyActions, TogglesFlipAndFlipBack) {
  WindowState s = paused_at(1.0f);
  qs::app::CameraController cam;
  const WindowState before = s;
  for (Key k : {Key::kTab, Key::kM, Key::kI, Key::kC}) qs::app::apply_key(k, s, cam);
  EXPECT_NE(s.show_panels, before.show_panels);
  EXPECT_NE(s.show_path, before.show_path);
  EXPECT_NE(s.interactive, before.interactive);
  EXPECT_NE(s.compare, before.compare);
  EXPECT_TRUE(s.compare_changed);
  for (Key k : {Key::kTab, Key::kM, Key::kI, Key::kC}) qs::app::apply_key(k, s, cam);
  EXPECT_EQ(s.show_panels, before.show_panels);
  EXPECT_EQ(s.show_path, before.show_path);
  EXPECT_EQ(s.interactive, before.interactive);
  EXPECT_EQ(s.compare, before.compare);
}

TEST(KeyActions, LShowsLbsAndDqsSideBySideOnlyWithASkinAndNeverWithC) {
  WindowState s = paused_at(1.0f);
  qs::app::CameraController cam;
  qs::app::apply_key(Key::kL, s, cam);  // the skull: nothing to compare, the status says why
  EXPECT_FALSE(s.compare_skin);
  EXPECT_NE(s.status.find("no skin"), std::string::npos) << s.status;
  EXPECT_TRUE(qs::app::compare_cell_labels(s).empty());
  s.has_skin = true;
  qs::app::apply_key(Key::kC, s, cam);
  qs::app::apply_key(Key::kL, s, cam);  // L turns C's grid off ...
  EXPECT_TRUE(s.compare_skin);
  EXPECT_FALSE(s.compare);
  const auto labels = qs::app::compare_cell_labels(s);
  ASSERT_EQ(labels.size(), 2u);
  EXPECT_EQ(labels[0].text, "LBS");
  EXPECT_EQ(labels[1].text, "DQS");
  qs::app::apply_key(Key::kC, s, cam);  // ... and C turns L's off
  EXPECT_TRUE(s.compare);
  EXPECT_FALSE(s.compare_skin);
  EXPECT_EQ(qs::app::compare_cell_labels(s).size(), s.compare_methods.size());
  qs::app::apply_key(Key::kL, s, cam);
  qs::app::apply_key(Key::kL, s, cam);
  EXPECT_FALSE(s.compare_skin);
  EXPECT_FALSE(s.compare);
  EXPECT_EQ(qs::app::key_from_name("L"), Key::kL);
}

TEST(KeyActions, PlaybackKeys) {
  WindowState s = paused_at(2.0f);
  qs::app::CameraController cam;
  qs::app::apply_key(Key::kRight, s, cam);
  EXPECT_NEAR(s.clock.time(), 2.0f + 1.0f / 30.0f, 1e-6f);
  qs::app::apply_key(Key::kLeft, s, cam);
  qs::app::apply_key(Key::kLeft, s, cam);
  EXPECT_NEAR(s.clock.time(), 2.0f - 1.0f / 30.0f, 1e-6f);
  qs::app::apply_key(Key::kRightBracket, s, cam);
  EXPECT_DOUBLE_EQ(s.clock.speed(), 2.0);
  qs::app::apply_key(Key::kLeftBracket, s, cam);
  qs::app::apply_key(Key::kLeftBracket, s, cam);
  EXPECT_DOUBLE_EQ(s.clock.speed(), 0.5);
  qs::app::apply_key(Key::kSpace, s, cam);
  EXPECT_FALSE(s.clock.paused());
  qs::app::apply_key(Key::kHome, s, cam);
  EXPECT_FLOAT_EQ(s.clock.time(), 0.0f);
}

TEST(KeyActions, RPutsTheCameraBackAndLeavesTheClock) {
  WindowState s = paused_at(3.0f);
  qs::app::CameraController cam;
  const qs::app::CameraController start;
  cam.walk(5.0f);
  cam.rotate_y(0.5f);
  ASSERT_NE(cam.position(), start.position());
  qs::app::apply_key(Key::kR, s, cam);
  EXPECT_EQ(cam.position(), start.position());
  EXPECT_EQ(cam.look(), start.look());
  EXPECT_FLOAT_EQ(s.clock.time(), 3.0f);
}

}  // namespace
