#include "render/capture.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>

#include "render/compare_grid.h"
#include "render/offscreen_target.h"
#include "render/png_writer.h"

namespace qs::render {

namespace {
void draw_progress(std::size_t done, std::size_t total) {
  constexpr int kWidth = 30;
  const int filled = total ? static_cast<int>(kWidth * done / total) : kWidth;
  char bar[kWidth + 1];
  for (int i = 0; i < kWidth; ++i) bar[i] = i < filled ? '#' : '.';
  bar[kWidth] = '\0';
  std::fprintf(stderr, "\r[%s] %zu/%zu frames", bar, done, total);
  if (done == total) std::fputc('\n', stderr);
  std::fflush(stderr);
}
}  // namespace

CaptureStats capture(const gpu::Context& ctx, Renderer& renderer, const anim::Clip& clip,
                     const std::vector<Shot>& shots, const CaptureOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  PngWriter writer;
  std::size_t done = 0;
  // The readback buffer is only valid during the callback: copy it out (into a written frame's buffer
  // when there is one) and let the worker encode it while the device renders the next frames.
  const GridLayout grid =
      options.compare.empty()
          ? GridLayout{}
          : grid_layout(renderer.extent().width, renderer.extent().height, options.compare.size());
  OffscreenTarget target(
      ctx, renderer.extent(), [&](std::uint64_t tag, const std::uint8_t* rgba, VkExtent2D e) {
        assets::Image image{e.width, e.height,
                            options.sink ? std::vector<std::uint8_t>{} : writer.spare_pixels()};
        image.rgba.assign(rgba, rgba + std::size_t(e.width) * e.height * 4);
        if (!grid.cells.empty())
          stamp_labels({image.rgba, int(e.width), int(e.height)}, grid, options.compare);
        if (options.sink)
          options.sink->push(tag, std::move(image));
        else
          writer.push(shots[tag].out, std::move(image), options.effort);
        ++done;
        if (options.progress) draw_progress(done, shots.size());
        if (options.on_frame) options.on_frame(done, shots.size());
      });
  // When the loop throws (a PNG write error rethrown by push from the sink, or a Vulkan error), the
  // frames still in flight copy into the target's buffers: they must complete before the target is
  // destroyed, and the renderer must not report them to it later.
  const struct DiscardInFlight {
    Renderer& renderer;
    ~DiscardInFlight() { renderer.discard_in_flight(); }
  } discard{renderer};
  CaptureStats stats;
  std::vector<double> cpu;
  anim::Sampler sampler(clip);  // a sequence's times run forward: the cursor's fast path
  std::vector<glm::mat4> cells(options.compare.size());
  for (std::size_t i = 0; i < shots.size(); ++i) {
    FrameInput in{shots[i].time, sampler.sample_world(shots[i].time), i};
    for (std::size_t c = 0; c < cells.size(); ++c)
      cells[c] = anim::world_matrix_with(clip, options.compare[c], shots[i].time);
    in.cells = cells;
    renderer.render_frame(target, in);
    cpu.push_back(renderer.last_cpu_seconds());
    stats.cpu_seconds += cpu.back();
  }
  renderer.finish(target);
  if (!cpu.empty()) {
    std::nth_element(cpu.begin(), cpu.begin() + cpu.size() / 2, cpu.end());
    stats.cpu_seconds_median = cpu[cpu.size() / 2];
  }
  writer.finish();
  if (options.sink) options.sink->finish();
  stats.frames = shots.size();
  stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return stats;
}

}  // namespace qs::render
