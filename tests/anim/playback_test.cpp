// Playback clocks: wrap keeping the overshoot, clamp when not looping, fixed timestep.
#include <gtest/gtest.h>

#include "anim/playback.h"

namespace qs::anim {
namespace {

TEST(Playback, WrapKeepsTheOvershoot) {
  EXPECT_FLOAT_EQ(wrap_time(8.25, 0, 8, true), 0.25f);
  EXPECT_FLOAT_EQ(wrap_time(17.5, 0, 8, true), 1.5f);
  EXPECT_FLOAT_EQ(wrap_time(-0.5, 0, 8, true), 7.5f);
  EXPECT_FLOAT_EQ(wrap_time(8.0, 0, 8, true), 0.0f);
  EXPECT_FLOAT_EQ(wrap_time(3.5, 2, 6, true), 3.5f);
  EXPECT_FLOAT_EQ(wrap_time(6.5, 2, 6, true), 2.5f);
}

TEST(Playback, ClampWhenNotLooping) {
  EXPECT_EQ(wrap_time(9.0, 0, 8, false), 8.0f);
  EXPECT_EQ(wrap_time(-1.0, 0, 8, false), 0.0f);
  EXPECT_EQ(wrap_time(3.0, 0, 8, false), 3.0f);
}

TEST(Playback, DegenerateClip) {
  EXPECT_EQ(wrap_time(5.0, 2, 2, true), 2.0f);
  EXPECT_EQ(wrap_time(std::numeric_limits<double>::quiet_NaN(), 0, 8, true), 0.0f);
}

TEST(Playback, ClockAdvancesPausesAndChangesSpeed) {
  PlaybackClock clock(0, 8, true);
  for (int i = 0; i < 60; ++i) clock.advance(1.0 / 60);
  EXPECT_NEAR(clock.time(), 1.0f, 1e-5f);
  clock.set_paused(true);
  clock.advance(1.0);
  EXPECT_NEAR(clock.time(), 1.0f, 1e-5f);
  clock.set_paused(false);
  clock.set_speed(2.0);
  clock.advance(4.0);  // 1 + 8 → wraps to 1, overshoot kept
  EXPECT_NEAR(clock.time(), 1.0f, 1e-5f);
  clock.seek(7.9);
  clock.set_speed(1.0);
  clock.advance(0.2);
  EXPECT_NEAR(clock.time(), 0.1f, 1e-5f);
  clock.restart();
  EXPECT_EQ(clock.time(), 0.0f);
}

TEST(Playback, ClockKeepsTheOvershootAcrossLoops) {
  // dt = 0.3 s over a 1 s clip overshoots the end by 0.2, 0.1 and 0.0 s: resetting to 0 at the end (the
  // book's loop) would lose those, so after ten steps (3.0 s, exactly three loops) the clock is back at 0.
  const float expected[] = {0.3f, 0.6f, 0.9f, 0.2f, 0.5f, 0.8f, 0.1f, 0.4f, 0.7f, 0.0f};
  PlaybackClock clock(0, 1, true);
  for (int i = 0; i < 10; ++i) {
    clock.advance(0.3);
    EXPECT_NEAR(clock.time(), expected[i], 1e-5f) << "after step " << i + 1;
  }
}

TEST(Playback, FixedStepIsReproducible) {
  EXPECT_FLOAT_EQ(fixed_step_time(0, 1.0 / 30, 0, 8, true), 0.0f);
  EXPECT_FLOAT_EQ(fixed_step_time(30, 1.0 / 30, 0, 8, true), 1.0f);
  EXPECT_FLOAT_EQ(fixed_step_time(250, 1.0 / 30, 0, 8, true), float(250.0 / 30 - 8));
  EXPECT_EQ(fixed_step_time(1000, 0.01, 0, 8, false), 8.0f);
}

}  // namespace
}  // namespace qs::anim
