// Headless capture: renders a list of (time, file) shots through the frames-in-flight renderer and an
// offscreen target with readback, and writes the PNGs on a worker thread, or hands the frames to a
// FrameSink (a video, a contact sheet); optionally each shot as the interpolation lab's compare grid.
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <vector>

#include "anim/clip.h"
#include "anim/compare.h"
#include "render/renderer.h"

namespace qs::render {

struct Shot {
  float time = 0.0f;  // animation time, already wrapped into the clip
  std::filesystem::path out;
};

// Where frames go instead of one PNG file per shot. push() is called on the capturing thread, once per
// shot, in shot order (index = the shot's position); it should hand the work to another thread so that
// rendering goes on. finish() is called after the last push and completes (and rethrows) the work.
// When capture throws, finish() is not called: the sink's destructor must drop what it holds.
class FrameSink {
 public:
  virtual ~FrameSink() = default;
  virtual void push(std::size_t index, assets::Image image) = 0;
  virtual void finish() = 0;
};

struct CaptureStats {
  std::size_t frames = 0;
  double seconds = 0.0;             // wall time of the whole loop, including the last PNG write
  double cpu_seconds = 0.0;         // sum of Renderer::last_cpu_seconds (update + record + submit)
  double cpu_seconds_median = 0.0;  // the median frame's
};

struct CaptureOptions {
  bool progress = false;  // draw a progress bar on stderr (callers pass isatty(stderr))
  assets::PngEffort effort = assets::PngEffort::Small;  // sequences use Fast
  // Called (on the capturing thread) after each PNG is handed to the writer: (written so far, total).
  std::function<void(std::size_t, std::size_t)> on_frame;
  FrameSink* sink = nullptr;  // null: each shot's PNG file (Shot::out)
  // Non-empty (at most kMaxCells, no duplicates): every shot is the compare grid (render/compare_grid.h),
  // cell i showing the skull placed by anim::world_matrix_with(clip, compare[i], time), labelled with
  // the method's name.
  std::vector<anim::Method> compare;
};
CaptureStats capture(const gpu::Context& ctx, Renderer& renderer, const anim::Clip& clip,
                     const std::vector<Shot>& shots, const CaptureOptions& options);

}  // namespace qs::render
