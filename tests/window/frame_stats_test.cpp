// The window's frame numbers (app/core/frame_stats.h) against values worked out by hand: the overlay's
// rate over half-second windows, intervals logged as still or moving by the frame they end, and the
// scene-path counts of the report.
#include <gtest/gtest.h>

#include "app/core/frame_stats.h"
#include "app/core/window_state.h"

namespace {

using qs::app::FrameStats;

TEST(FrameStats, RateChangesOncePerHalfSecondWindow) {
  FrameStats s;
  s.add_interval(0.2);
  s.add_interval(0.2);
  EXPECT_EQ(s.fps(), 0.0);  // 0.4 s gathered: no window complete yet
  s.add_interval(0.2);      // 3 frames in 0.6 s
  EXPECT_DOUBLE_EQ(s.fps(), 5.0);
  EXPECT_DOUBLE_EQ(s.frame_ms(), 200.0);
  for (int i = 0; i < 9; ++i) s.add_interval(0.05);  // 0.45 s of a new window: unchanged
  EXPECT_DOUBLE_EQ(s.fps(), 5.0);
  s.add_interval(0.15);  // 10 frames in 0.6 s
  EXPECT_NEAR(s.fps(), 10.0 / 0.6, 1e-9);
  EXPECT_NEAR(s.frame_ms(), 60.0, 1e-9);
}

// The stats line never reads "0.0 fps 0.0 ms": before the first rate window it gives the last frame's
// time, and while the window settles before idling it says so (a rate means nothing then).
TEST(FrameStats, StatsLineShowsTheLastFrameBeforeARateAndWhileIdle) {
  FrameStats f;
  EXPECT_EQ(f.last_ms(), 0.0);
  f.add_interval(0.015);
  f.add_interval(0.02);
  EXPECT_DOUBLE_EQ(f.last_ms(), 20.0);
  qs::app::WindowStats st;
  st.fps = f.fps();
  st.frame_ms = f.frame_ms();
  st.last_frame_ms = f.last_ms();
  st.cpu_ms = 1.5;
  st.width = 800;
  st.height = 600;
  st.present_mode = "FIFO";
  st.frames = 3;
  EXPECT_EQ(qs::app::stats_text(st), "frame 20.0 ms (CPU 1.50 ms)  800x600 FIFO  MSAA 1x  3 frames");
  st.idle = true;
  EXPECT_EQ(qs::app::stats_text(st),
            "idle, last frame 20.0 ms (CPU 1.50 ms)  800x600 FIFO  MSAA 1x  3 frames");
  st.idle = false;
  st.fps = 60.0;
  st.frame_ms = 16.7;
  EXPECT_EQ(qs::app::stats_text(st), "60.0 fps  16.7 ms (CPU 1.50 ms)  800x600 FIFO  MSAA 1x  3 frames");
}

TEST(FrameStats, TitleSaysIdleRatherThanTheLastRate) {
  qs::app::WindowStats st;
  EXPECT_EQ(qs::app::window_title(st), "quatskull");  // before the first half-second rate
  st.fps = 59.96;
  EXPECT_EQ(qs::app::window_title(st), "quatskull - 60.0 fps");
  st.idle = true;  // the rate stays in st.fps, but the window stops drawing: no figure
  EXPECT_EQ(qs::app::window_title(st), "quatskull - idle");
}

// After an idle wait the title says "quatskull" until a new half-second window is complete: neither the
// rate from before the wait nor the frames of an unfinished window before it count.
TEST(FrameStats, AWaitRestartsTheRateSoTheTitleShowsNoStaleOne) {
  FrameStats s;
  for (int i = 0; i < 32; ++i) s.add_interval(1.0 / 64);  // 0.5 s
  EXPECT_DOUBLE_EQ(s.fps(), 64.0);
  s.add_interval(0.125);  // the start of a window the wait cuts short
  s.restart_rate();
  EXPECT_EQ(s.fps(), 0.0);
  EXPECT_EQ(s.frame_ms(), 0.0);
  qs::app::WindowStats st;
  st.fps = s.fps();
  EXPECT_EQ(qs::app::window_title(st), "quatskull");
  for (int i = 0; i < 7; ++i) s.add_interval(0.0625);
  EXPECT_EQ(s.fps(), 0.0);  // 0.4375 s since the wait (with the 0.125 s before it, 0.5625 s)
  s.add_interval(0.0625);   // 8 frames in 0.5 s
  EXPECT_DOUBLE_EQ(s.fps(), 16.0);
  EXPECT_DOUBLE_EQ(s.frame_ms(), 62.5);
}

TEST(FrameStats, IntervalsCountForTheFrameTheyEnd) {
  FrameStats s;
  qs::render::Camera a, b;
  b.eye.x += 1.0f;
  EXPECT_FALSE(s.track_camera(a, 1.0));     // first frame: its interval includes the start-up, not logged
  EXPECT_FALSE(s.track_camera(a, 0.010));   // ends frame 1 (still)
  EXPECT_TRUE(s.track_camera(b, 0.020));    // ends frame 2 (still); this frame moved
  EXPECT_FALSE(s.track_camera(b, 0.030));   // ends frame 3, which moved
  EXPECT_FALSE(s.track_camera(b, 0.040));   // ends frame 4 (still)
  b.fov_y *= 0.5f;                          // a zoom is a camera change too
  EXPECT_TRUE(s.track_camera(b, 0.050));    // ends frame 5 (still)
  EXPECT_EQ(s.times().still().frames, 4u);  // 10, 20, 40, 50 ms
  EXPECT_DOUBLE_EQ(s.times().still().median_ms, 30.0);
  EXPECT_EQ(s.times().moving().frames, 1u);  // 30 ms
  EXPECT_DOUBLE_EQ(s.times().moving().median_ms, 30.0);
  EXPECT_EQ(s.times().all().frames, 5u);
}

TEST(FrameStats, CountsScenePathsAndTrilinearFrames) {
  FrameStats s;
  using qs::render::FramePath;
  s.count_scene_frame(FramePath::kRebuilt, false);
  s.count_scene_frame(FramePath::kCached, false);
  s.count_scene_frame(FramePath::kCached, false);
  s.count_scene_frame(FramePath::kDirect, true);
  s.count_scene_frame(FramePath::kDirect, true);
  s.count_scene_frame(FramePath::kDirect, false);
  const auto& n = s.scene_frames();
  EXPECT_EQ(n.redrawn, 1u);
  EXPECT_EQ(n.cached, 2u);
  EXPECT_EQ(n.direct, 3u);
  EXPECT_EQ(n.trilinear, 2u);
}

}  // namespace
