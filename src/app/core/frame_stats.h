// The numbers the window keeps about its frames: the overlay's rate (frames per second and the mean
// frame time over half-second windows), the --report's frame intervals split by whether the camera moved
// (FrameTimes), and how the renderer drew each frame (the report's scene_frames).
#pragma once

#include <cstdint>
#include <optional>

#include "app/core/frame_times.h"
#include "app/core/window_report.h"
#include "render/scene.h"
#include "render/static_layer.h"

namespace qs::app {

class FrameStats {
 public:
  static constexpr double kRateWindow = 0.5;  // seconds per fps() / frame_ms() update

  // Every drawn frame's interval since the previous one. fps() and frame_ms() change once the intervals
  // since their last change add up to kRateWindow: they are over that window, then a new one starts.
  void add_interval(double seconds);
  // The window waited for events (idle or minimised): the rate window starts again with the next
  // interval and fps() and frame_ms() are 0 until it is complete, so that no rate from before the wait
  // is shown (the title and the stats line) as the rate after it.
  void restart_rate();
  double fps() const { return fps_; }
  double frame_ms() const { return frame_ms_; }
  // The last interval in milliseconds (0 before the first): what the stats line shows while fps() has no
  // window yet, or while the window settles before idling.
  double last_ms() const { return last_ms_; }

  // Once per drawn frame with its camera and its interval: returns whether `cam` differs from the
  // previous frame's. The interval ends the previous frame, so it is logged as still or moving by that
  // frame's camera; the first frame's is not logged (it includes the start-up).
  bool track_camera(const render::Camera& cam, double seconds);
  const FrameTimes& times() const { return times_; }

  // A frame the renderer drew along `path`, with trilinear filtering or not.
  void count_scene_frame(render::FramePath path, bool trilinear);
  const WindowReport::SceneFrames& scene_frames() const { return scene_frames_; }

 private:
  double window_seconds_ = 0.0;
  std::uint64_t window_frames_ = 0;
  double fps_ = 0.0, frame_ms_ = 0.0, last_ms_ = 0.0;
  std::optional<render::Camera> last_camera_;
  bool last_moved_ = false;
  FrameTimes times_;
  WindowReport::SceneFrames scene_frames_;
};

}  // namespace qs::app
