// Headless capture: renders a list of animation times through the frames-in-flight renderer and an
// offscreen target with readback, and hands each read-back frame to a media::FrameSink that the caller
// chose (PNG files, a video, a contact sheet); optionally each frame as the interpolation lab's compare
// grid. Render knows no file format: encoding is the sink's.
#pragma once

#include <cstddef>
#include <functional>
#include <span>
#include <vector>

#include "anim/clip.h"
#include "anim/compare.h"
#include "media/frame_sink.h"
#include "render/renderer.h"

namespace qs::render {

struct CaptureStats {
  std::size_t frames = 0;
  double seconds = 0.0;             // wall time of the whole loop, including the sink's finish()
  double cpu_seconds = 0.0;         // sum of Renderer::last_cpu_seconds (update + record + submit)
  double cpu_seconds_median = 0.0;  // the median frame's
};

struct CaptureOptions {
  // Called (on the capturing thread) after each frame is handed to the sink: (handed so far, total).
  // The caller reports progress with it; capture prints nothing.
  std::function<void(std::size_t, std::size_t)> on_frame;
  // Non-empty (at most kMaxCells, no duplicates): every frame is the compare grid (render/compare_grid.h),
  // cell i showing the skull placed by anim::world_matrix_with(clip, compare[i], time), labelled with
  // the method's name.
  std::vector<anim::Method> compare;
  // With a skinned mesh (Scene::skin): its joint palette at an animation time (FrameInput::palette;
  // valid until the next call), and the skinning the vertex shader does. Unset: the bind pose.
  std::function<std::span<const glm::mat4>(float time)> palette;
  SkinMode skin = SkinMode::kLbs;
  // Non-empty (and `compare` empty): every frame is the compare grid of these skinnings (--compare-skin),
  // cell i showing the same pose and placement skinned by compare_skin[i], labelled "LBS" or "DQS".
  std::vector<SkinMode> compare_skin;
};
// times[i] (animation times, already wrapped into the clip) is frame i, pushed to `sink` as index i;
// sink.finish() is called after the last frame. Throws what the renderer or the sink throws.
CaptureStats capture(const gpu::Context& ctx, Renderer& renderer, const anim::Clip& clip,
                     const std::vector<float>& times, media::FrameSink& sink, const CaptureOptions& options);

}  // namespace qs::render
