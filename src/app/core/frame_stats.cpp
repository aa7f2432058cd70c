#include "app/core/frame_stats.h"

namespace qs::app {

namespace {
bool same_pose(const render::Camera& a, const render::Camera& b) {
  return a.eye == b.eye && a.look == b.look && a.up == b.up && a.fov_y == b.fov_y;
}
}  // namespace

void FrameStats::add_interval(double seconds) {
  last_ms_ = 1000.0 * seconds;
  window_seconds_ += seconds;
  ++window_frames_;
  if (window_seconds_ < kRateWindow) return;
  fps_ = double(window_frames_) / window_seconds_;
  frame_ms_ = 1000.0 * window_seconds_ / double(window_frames_);
  window_seconds_ = 0.0;
  window_frames_ = 0;
}

void FrameStats::restart_rate() {
  window_seconds_ = 0.0;
  window_frames_ = 0;
  fps_ = frame_ms_ = 0.0;
}

bool FrameStats::track_camera(const render::Camera& cam, double seconds) {
  if (last_camera_) times_.add(seconds, last_moved_);
  last_moved_ = last_camera_ && !same_pose(cam, *last_camera_);
  last_camera_ = cam;
  return last_moved_;
}

void FrameStats::count_scene_frame(render::FramePath path, bool trilinear) {
  switch (path) {
    case render::FramePath::kCached:
      ++scene_frames_.cached;
      break;
    case render::FramePath::kRebuilt:
      ++scene_frames_.redrawn;
      break;
    case render::FramePath::kDirect:
      ++scene_frames_.direct;
      break;
  }
  if (trilinear) ++scene_frames_.trilinear;
}

}  // namespace qs::app
