// The controls' actions (Space, [ ], ←/→, Home) and the --script-window test-hook parser.
#include <stdexcept>

#include <gtest/gtest.h>

#include "app/core/window_script.h"
#include "app/core/window_state.h"

namespace {

using qs::app::WindowState;

WindowState state_at(float t) {
  WindowState s;
  s.clock = qs::anim::PlaybackClock(0.0f, 8.0f, true);
  s.clock.seek(t);
  return s;
}

TEST(WindowControls, SpaceTogglesPause) {
  WindowState s = state_at(1.0f);
  EXPECT_FALSE(s.clock.paused());
  qs::app::toggle_pause(s);
  EXPECT_TRUE(s.clock.paused());
  s.clock.advance(1.0);
  EXPECT_FLOAT_EQ(s.clock.time(), 1.0f);
  qs::app::toggle_pause(s);
  s.clock.advance(0.5);
  EXPECT_FLOAT_EQ(s.clock.time(), 1.5f);
}

TEST(WindowControls, BracketsHalveAndDoubleWithinLimits) {
  WindowState s = state_at(0.0f);
  qs::app::change_speed(s, 2.0);
  EXPECT_DOUBLE_EQ(s.clock.speed(), 2.0);
  qs::app::change_speed(s, 0.5);
  qs::app::change_speed(s, 0.5);
  EXPECT_DOUBLE_EQ(s.clock.speed(), 0.5);
  for (int i = 0; i < 20; ++i) qs::app::change_speed(s, 0.5);
  EXPECT_DOUBLE_EQ(s.clock.speed(), 1.0 / 16.0);
  for (int i = 0; i < 20; ++i) qs::app::change_speed(s, 2.0);
  EXPECT_DOUBLE_EQ(s.clock.speed(), 16.0);
}

TEST(WindowControls, ArrowsStepOneThirtiethOnlyWhenPaused) {
  WindowState s = state_at(2.0f);
  qs::app::step(s, +1);
  EXPECT_FLOAT_EQ(s.clock.time(), 2.0f);  // playing: ignored
  s.clock.set_paused(true);
  qs::app::step(s, +1);
  EXPECT_NEAR(s.clock.time(), 2.0f + 1.0f / 30.0f, 1e-6f);
  qs::app::step(s, -1);
  qs::app::step(s, -1);
  EXPECT_NEAR(s.clock.time(), 2.0f - 1.0f / 30.0f, 1e-6f);
}

TEST(WindowControls, StepBackFromTheStartWrapsWhenLooping) {
  WindowState s = state_at(0.0f);
  s.clock.set_paused(true);
  qs::app::step(s, -1);
  EXPECT_NEAR(s.clock.time(), 8.0f - 1.0f / 30.0f, 1e-5f);
}

TEST(WindowControls, HomeRestarts) {
  WindowState s = state_at(5.0f);
  qs::app::restart(s);
  EXPECT_FLOAT_EQ(s.clock.time(), 0.0f);
}

TEST(WindowScript, ParsesEveryAction) {
  const auto steps =
      qs::app::parse_script("5:640x480,10:iconify=250,12:iconify,14:restore,20:key=F2,21:key=[");
  ASSERT_EQ(steps.size(), 6u);
  EXPECT_EQ(steps[0].frame, 5);
  EXPECT_EQ(steps[0].kind, qs::app::ScriptStep::Kind::kResize);
  EXPECT_EQ(steps[0].width, 640);
  EXPECT_EQ(steps[0].height, 480);
  EXPECT_EQ(steps[1].kind, qs::app::ScriptStep::Kind::kIconify);
  EXPECT_EQ(steps[1].milliseconds, 250);
  EXPECT_EQ(steps[2].milliseconds, 500);
  EXPECT_EQ(steps[3].kind, qs::app::ScriptStep::Kind::kRestore);
  EXPECT_EQ(steps[4].kind, qs::app::ScriptStep::Kind::kKey);
  EXPECT_EQ(steps[4].key, qs::app::Key::kF2);
  EXPECT_EQ(steps[5].key, qs::app::Key::kLeftBracket);
  const std::vector<qs::app::ScriptStep> move = qs::app::parse_script("3:move=12,4:key=I");
  ASSERT_EQ(move.size(), 2u);
  EXPECT_EQ(move[0].kind, qs::app::ScriptStep::Kind::kMove);
  EXPECT_EQ(move[0].frames, 12);
  EXPECT_EQ(move[1].key, qs::app::Key::kI);
  EXPECT_TRUE(qs::app::parse_script("").empty());
}

TEST(WindowScript, ParsesTheEditorsSteps) {
  using Kind = qs::app::ScriptStep::Kind;
  using qs::app::KeyField;
  const auto steps = qs::app::parse_script(
      "2:focus=1.translation.y,3:key=Escape,4:edit=0.time=-0.25,5:edit=2.quaternion.w=1e-3,6:key=Ctrl+Shift+"
      "Z,"
      "7:key=Ctrl+Y,8:key=Ctrl+S,9:answer=save,9:answer=discard,9:answer=cancel,10:close,11:focus=3.scale");
  ASSERT_EQ(steps.size(), 12u);
  EXPECT_EQ(steps[0].kind, Kind::kFocus);
  EXPECT_EQ(steps[0].field.key, 1);
  EXPECT_EQ(steps[0].field.field, KeyField::kTranslationY);
  EXPECT_EQ(steps[1].key, qs::app::Key::kEscape);
  EXPECT_EQ(steps[2].kind, Kind::kEdit);
  EXPECT_EQ(steps[2].field.key, 0);
  EXPECT_EQ(steps[2].field.field, KeyField::kTime);
  EXPECT_EQ(steps[2].field.value, -0.25f);
  EXPECT_EQ(steps[3].field.field, KeyField::kQuaternionW);
  EXPECT_EQ(steps[3].field.value, 1e-3f);
  EXPECT_EQ(steps[4].key, qs::app::Key::kCtrlShiftZ);
  EXPECT_EQ(steps[5].key, qs::app::Key::kCtrlY);
  EXPECT_EQ(steps[6].key, qs::app::Key::kCtrlS);
  EXPECT_EQ(steps[7].kind, Kind::kAnswer);
  EXPECT_EQ(steps[7].answer, qs::app::PromptAnswer::kSave);
  EXPECT_EQ(steps[8].answer, qs::app::PromptAnswer::kDiscard);
  EXPECT_EQ(steps[9].answer, qs::app::PromptAnswer::kCancel);
  EXPECT_EQ(steps[10].kind, Kind::kClose);
  EXPECT_EQ(steps[11].field.field, KeyField::kScale);
  for (const char* name : {"time", "translation.x", "translation.z", "scale", "scale.x", "scale.z", "axis.x",
                           "axis.z", "degrees", "quaternion.x", "quaternion.w"}) {
    const auto f = qs::app::key_field_from_name(name);
    ASSERT_TRUE(f.has_value()) << name;
    EXPECT_EQ(std::string(qs::app::key_field_name(*f)), name);
  }
}

TEST(WindowScript, EditorStepErrorsNameTheProblem) {
  const auto message = [](const char* script) {
    try {
      qs::app::parse_script(script);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("(accepted)");
  };
  EXPECT_EQ(message("3:focus=time"),
            "--script-window: expected KEY.FIELD (e.g. 2.time), got 'time' in '3:focus=time'");
  EXPECT_EQ(message("3:focus=1.speed"),
            "--script-window: unknown field 'speed' in '3:focus=1.speed' (time, translation.x|y|z, scale, "
            "scale.x|y|z, axis.x|y|z, degrees, quaternion.x|y|z|w)");
  EXPECT_EQ(message("3:focus=x.time"), "--script-window: bad number 'x' in '3:focus=x.time'");
  EXPECT_EQ(message("3:edit=1.time"), "--script-window: expected edit=KEY.FIELD=VALUE, got '3:edit=1.time'");
  EXPECT_EQ(message("3:edit=1.time=abc"),
            "--script-window: bad value 'abc' in '3:edit=1.time=abc' (a finite number)");
  EXPECT_EQ(message("3:edit=1.time=inf"),
            "--script-window: bad value 'inf' in '3:edit=1.time=inf' (a finite number)");
  EXPECT_EQ(message("3:edit=1.time=2x"),
            "--script-window: bad value '2x' in '3:edit=1.time=2x' (a finite number)");
  EXPECT_EQ(message("3:answer=yes"),
            "--script-window: expected answer=save|discard|cancel, got '3:answer=yes'");
  EXPECT_EQ(message("3:key=Ctrl+Q"), "--script-window: unknown key 'Ctrl+Q' in '3:key=Ctrl+Q'");
  for (const char* bad : {"3:closed", "3:focus=", "3:edit=", "3:edit==1", "3:answer=", "3:focus=-1.time"})
    EXPECT_THROW(qs::app::parse_script(bad), std::invalid_argument) << bad;
}

TEST(WindowScript, RejectsMalformedSteps) {
  for (const char* bad : {"5", "x:640x480", "5:640", "5:0x480", "5:iconify=-1", "5:iconify250", "5:key=Q",
                          "10:640x480,5:800x600", "5:jump", "5:move=x", "5:move=-2"})
    EXPECT_THROW(qs::app::parse_script(bad), std::invalid_argument) << bad;
}

}  // namespace
