// The cases behind `quatskull bench`, run so that their ratios hold on a busy machine: every case runs
// a chunk of frames in turn, the order alternating direction from one round to the next (a load swing
// then hits every case alike), for several rounds in one process; each round gives every case's
// ms/frame and its ratio to a named baseline in the same round, and the report takes medians and
// ranges over the rounds. Frames spread over the whole clip (near and far skull), each chunk covering
// all of it. It sits in app because it drives both the renderer and the PNG encoder (media). No
// printing here: the caller (cli/cmd_bench.cpp) formats the report.
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "anim/clip.h"
#include "render/renderer.h"
#include "render/scene.h"

namespace qs::app {

struct FrameBenchOptions {
  int chunk = 10;             // frames per case per round
  int rounds = 5;             // measured rounds
  int warmup = 10;            // unmeasured frames per case before the first round (caches built etc.)
  bool static_cache = true;   // for the readback and capture cases (full and cached are fixed)
  std::filesystem::path dir;  // an empty directory for the capture and encode cases' PNG files
  // With a skinned mesh in the scene (Scene::skin, a skinned --model): its palette at an animation time
  // and the skinning, as render passes them; every case draws it skinned, and two cases are added:
  // unskinned (the loop renderer of a copy of the scene without the skin: the same mesh drawn rigid in
  // its bind pose, no palette computed) and skinned (the loop renderer, the palette computed and
  // skinned in the vertex shader), its ratio to unskinned.
  std::function<std::span<const glm::mat4>(float)> palette;
  render::SkinMode skin = render::SkinMode::kLbs;
};

// One case's figures, one entry per measured round.
struct FrameBenchCase {
  std::string name;      // full, cached, readback, capture, encode[, unskinned, skinned]
  std::string what;      // one line: what a frame of this case does
  std::string baseline;  // what `ratio` divides by ("" for the reference case itself)
  std::vector<double> ms_per_frame;
  std::vector<double> ratio;   // ms_per_frame / the baseline's in the same round
  std::vector<double> cpu_us;  // median update + record + submit of the round's frames (0: no renderer)
  // CPU time of every thread of the process (lavapipe's and the PNG worker's included) per frame: the
  // work a frame costs, which other processes on a busy machine disturb less than the wall time.
  std::vector<double> process_cpu_ms;
};

struct FrameBenchReport {
  VkExtent2D extent{};
  VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
  int chunk = 0, rounds = 0;
  std::vector<float> times;  // every animation time a round's chunks use, in order
  std::vector<FrameBenchCase> cases;
  gpu::AllocatorStats memory;  // device memory after the last round, every case's resources alive
};

// Holds one round's frames (chunk x extent x 4 bytes) in memory for the encode case.
// Contract: `renderer` holds the extent, MSAA and shader directory for every case's renderer (its
// static_cache is ignored); `scene`, `textures` and `clip` are the demo's. chunk >= 1, rounds >= 1,
// warmup >= 0.
// Returns the cases in the order listed in FrameBenchCase::name. Throws gpu::Error on Vulkan failures
// and std::runtime_error when a PNG cannot be written.
FrameBenchReport run_frame_bench(const gpu::Context& ctx, const render::Scene& scene,
                                 const std::vector<assets::Image>& textures, const anim::Clip& clip,
                                 const render::RendererOptions& renderer, const FrameBenchOptions& options);

// Median and range of a list of figures (the bench's summary of its rounds).
struct Spread {
  double median = 0.0, min = 0.0, max = 0.0;
};
Spread spread(std::vector<double> v);

}  // namespace qs::app
