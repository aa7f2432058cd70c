#include "render/capture.h"

#include <algorithm>
#include <chrono>
#include <cstring>

#include "render/compare_grid.h"
#include "render/offscreen_target.h"

namespace qs::render {

CaptureStats capture(const gpu::Context& ctx, Renderer& renderer, const anim::Clip& clip,
                     const std::vector<float>& times, media::FrameSink& sink, const CaptureOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  std::size_t done = 0;
  // The readback buffer is only valid during the callback: copy it out (into a consumed frame's buffer
  // when the sink has one) and let the sink's worker encode it while the device renders the next frames.
  const std::vector<CellLabel> labels =
      options.compare.empty() ? skin_labels(options.compare_skin) : method_labels(options.compare);
  const GridLayout grid = labels.empty()
                              ? GridLayout{}
                              : grid_layout(renderer.extent().width, renderer.extent().height, labels.size());
  OffscreenTarget target(ctx, renderer.extent(),
                         [&](std::uint64_t tag, const std::uint8_t* rgba, VkExtent2D e) {
                           assets::Image image{e.width, e.height, sink.spare_pixels()};
                           image.rgba.assign(rgba, rgba + std::size_t(e.width) * e.height * 4);
                           if (!grid.cells.empty())
                             stamp_labels({image.rgba, int(e.width), int(e.height)}, grid, labels);
                           sink.push(tag, std::move(image));
                           ++done;
                           if (options.on_frame) options.on_frame(done, times.size());
                         });
  // When the loop throws (an encoder or write error rethrown by the sink's push, or a Vulkan error), the
  // frames still in flight copy into the target's buffers: they must complete before the target is
  // destroyed, and the renderer must not report them to it later.
  const struct DiscardInFlight {
    Renderer& renderer;
    ~DiscardInFlight() { renderer.discard_in_flight(); }
  } discard{renderer};
  CaptureStats stats;
  std::vector<double> cpu;
  anim::Sampler sampler(clip);  // a sequence's times run forward: the cursor's fast path
  std::vector<glm::mat4> cells(labels.size());
  for (std::size_t i = 0; i < times.size(); ++i) {
    FrameInput in{times[i], sampler.sample_world(times[i]), i};
    for (std::size_t c = 0; c < cells.size(); ++c)
      cells[c] = options.compare.empty() ? in.skull_world
                                         : anim::world_matrix_with(clip, options.compare[c], times[i]);
    in.cells = cells;
    if (options.palette) in.palette = options.palette(times[i]);
    in.skin = options.skin;
    if (options.compare.empty()) in.cell_skins = options.compare_skin;
    renderer.render_frame(target, in);
    cpu.push_back(renderer.last_cpu_seconds());
    stats.cpu_seconds += cpu.back();
  }
  renderer.finish(target);
  if (!cpu.empty()) {
    std::nth_element(cpu.begin(), cpu.begin() + cpu.size() / 2, cpu.end());
    stats.cpu_seconds_median = cpu[cpu.size() / 2];
  }
  sink.finish();
  stats.frames = times.size();
  stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return stats;
}

}  // namespace qs::render
