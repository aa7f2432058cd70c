// IdleGate: what counts as a change, the grace frames after one, and what always draws.
#include "app/core/idle_gate.h"

#include <gtest/gtest.h>

namespace qs::app {
namespace {

// Draws the start-up grace frames with nothing changing; the next iteration is the first one idle.
IdleGate settled(int grace = 3) {
  IdleGate g(true, grace);
  for (int i = 0; i < grace; ++i) EXPECT_TRUE(g.should_draw({}));
  return g;
}

TEST(IdleGate, NothingChangingSkipsAfterTheGraceFrames) {
  IdleGate g = settled();
  EXPECT_FALSE(g.should_draw({}));
  EXPECT_FALSE(g.should_draw({}));
  EXPECT_EQ(g.skipped(), 2u);
}

TEST(IdleGate, EachFactIsAChangeThatDrawsAtOnce) {
  const IdleFacts changes[] = {{.clock_running = true},  {.camera_moving = true},   {.input = true},
                               {.ui_animating = true},   {.content_changed = true}, {.capture_pending = true},
                               {.script_pending = true}, {.quitting = true}};
  for (const IdleFacts& f : changes) {
    IdleGate g = settled();
    ASSERT_FALSE(g.should_draw({}));
    EXPECT_TRUE(g.should_draw(f));  // answered in this iteration, not after a wait
    EXPECT_EQ(g.skipped(), 1u);
  }
}

TEST(IdleGate, InputKeepsDrawingForTheGraceFrames) {
  IdleGate g = settled(3);
  EXPECT_TRUE(g.should_draw({.input = true}));
  EXPECT_FALSE(g.settling());  // a change: the stats line gives its rate
  EXPECT_TRUE(g.should_draw({}));
  EXPECT_TRUE(g.settling());  // a grace frame: the stats line says idle
  EXPECT_TRUE(g.should_draw({}));
  EXPECT_TRUE(g.should_draw({}));
  EXPECT_TRUE(g.settling());
  EXPECT_FALSE(g.should_draw({}));
  EXPECT_FALSE(g.settling());
  EXPECT_EQ(g.skipped(), 1u);
}

TEST(IdleGate, PendingCaptureOrScriptStepAlwaysDraws) {
  IdleGate g = settled();
  for (int i = 0; i < 10; ++i) {
    EXPECT_TRUE(g.should_draw({.capture_pending = true}));
    EXPECT_TRUE(g.should_draw({.script_pending = true}));
  }
  EXPECT_EQ(g.skipped(), 0u);
}

TEST(IdleGate, DisabledAlwaysDraws) {
  IdleGate g(false);
  for (int i = 0; i < 10; ++i) EXPECT_TRUE(g.should_draw({}));
  EXPECT_FALSE(g.settling());  // --no-idle, --quit-after: it never stops drawing
  EXPECT_EQ(g.skipped(), 0u);
}

}  // namespace
}  // namespace qs::app
