// The window's frame-time log (app/core/frame_times.h): medians in milliseconds, split by whether the
// camera moved, and bounded memory that keeps the most recent intervals.
#include <gtest/gtest.h>

#include "app/core/frame_times.h"

namespace {

using qs::app::FrameTimes;

TEST(FrameTimes, MediansPerKindAndOverall) {
  FrameTimes t;
  EXPECT_EQ(t.all().frames, 0u);
  EXPECT_EQ(t.all().median_ms, 0.0);
  for (double s : {0.010, 0.030, 0.020}) t.add(s, false);
  for (double s : {0.050, 0.040}) t.add(s, true);
  EXPECT_EQ(t.still().frames, 3u);
  EXPECT_DOUBLE_EQ(t.still().median_ms, 20.0);
  EXPECT_EQ(t.moving().frames, 2u);
  EXPECT_DOUBLE_EQ(t.moving().median_ms, 45.0);  // even count: the mean of the middle two
  EXPECT_EQ(t.all().frames, 5u);
  EXPECT_DOUBLE_EQ(t.all().median_ms, 30.0);
}

TEST(FrameTimes, KeepsTheMostRecentIntervalsWhenFull) {
  FrameTimes t;
  for (std::size_t i = 0; i < FrameTimes::kMaxSamples; ++i) t.add(1.0, false);  // 1000 ms each
  EXPECT_EQ(t.still().frames, FrameTimes::kMaxSamples);
  for (std::size_t i = 0; i < FrameTimes::kMaxSamples / 2 + 1; ++i) t.add(0.001, false);  // 1 ms each
  // The older half was dropped at the first add past the bound: 1 ms intervals are the majority now.
  EXPECT_LE(t.still().frames, FrameTimes::kMaxSamples);
  EXPECT_DOUBLE_EQ(t.still().median_ms, 1.0);
}

}  // namespace
