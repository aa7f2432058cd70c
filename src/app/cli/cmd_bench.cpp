// `quatskull bench`: frame-time measurements of the headless renderer, side by side in one run:
//   bare     one pipeline, only the skull mesh (repeated to the full scene's triangle count), one
//            fence: every frame is waited for before the next one is recorded;
//   draw     the full scene with kFramesInFlight frames in flight, nothing read back;
//   readback the same plus the per-frame copy into host memory, read on the CPU after the fence;
//   capture  the `quatskull render --frames` path: render + readback + PNG files on the worker thread.
// Times are wall-clock per frame over --frames frames after --warmup frames; "cpu" is update + record
// + submit per frame, without any waits.
#include <unistd.h>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <numeric>
#include <string>
#include <vector>

#include <glm/ext/matrix_transform.hpp>

#include "anim/playback.h"
#include "app/cli/commands.h"
#include "app/core/exit_codes.h"
#include "app/core/gpu_run.h"
#include "app/core/scene_assets.h"
#include "assets/textures.h"
#include "render/capture.h"
#include "render/offscreen_target.h"

namespace qs::app {
namespace {

struct BenchCliOptions {
  GpuCliOptions gpu;
  SceneCliOptions scene;
  int frames = 120;
  int warmup = 10;
  bool keep = false;
};

struct Result {
  std::string name;
  double ms_per_frame = 0.0;
  double cpu_us = 0.0;  // median update + record + submit
  std::uint64_t triangles = 0;
};

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

using Clock = std::chrono::steady_clock;

float frame_time(const anim::Clip& clip, int f) {
  return anim::fixed_step_time(f, 1.0 / kDefaultFps, clip.start_time(), clip.end_time(), clip.loop());
}

// Runs warmup + frames frames; `sync` waits for each frame before the next (the bare baseline). The
// skull's pose comes from a cursor sampler over the clip, as in `render` and the window.
Result run_loop(const std::string& name, render::Renderer& r, render::Target& target, const anim::Clip& clip,
                const BenchCliOptions& o, bool sync) {
  anim::Sampler sampler(clip);
  std::vector<double> cpu;
  Clock::time_point t0;
  for (int f = 0; f < o.warmup + o.frames; ++f) {
    if (f == o.warmup) {
      r.finish(target);  // measured frames start with an idle device
      t0 = Clock::now();
    }
    const float t = frame_time(clip, f);
    r.render_frame(target, {t, sampler.sample_world(t), std::uint64_t(f)});
    if (f >= o.warmup) cpu.push_back(r.last_cpu_seconds());
    if (sync) r.finish(target);
  }
  r.finish(target);
  const double s = std::chrono::duration<double>(Clock::now() - t0).count();
  return {name, 1e3 * s / o.frames, 1e6 * median(cpu), r.triangles_per_frame()};
}

// What every case is measured with.
struct Bench {
  gpu::Context& ctx;
  const SceneAssets& a;
  const render::RendererOptions& ro;
  const BenchCliOptions& o;
};

// Draw: the full scene, frames in flight, nothing read back.
Result draw_case(const Bench& b, render::Renderer& full) {
  render::OffscreenTarget draw_only(b.ctx, b.ro.extent, nullptr);
  return run_loop("full scene, draw only", full, draw_only, b.a.clip, b.o, false);
}

// Readback: the same plus the per-frame copy into host memory, read on the CPU.
Result readback_case(const Bench& b, render::Renderer& full) {
  std::vector<std::uint8_t> sink_copy;
  render::OffscreenTarget readback(
      b.ctx, b.ro.extent, [&](std::uint64_t, const std::uint8_t* px, VkExtent2D e) {
        sink_copy.assign(px, px + std::size_t(e.width) * e.height * 4);  // the CPU really reads it
      });
  return run_loop("full scene + readback", full, readback, b.a.clip, b.o, false);
}

// Capture: the real `render --frames` path, files into a temporary directory.
Result capture_case(const Bench& b) {
  char tmpl[] = "/tmp/quatskull-bench-XXXXXX";
  if (!mkdtemp(tmpl)) throw std::runtime_error("cannot create a temporary directory");
  const std::filesystem::path dir(tmpl);
  render::Renderer full(b.ctx, b.a.scene, b.a.textures, b.ro);
  std::vector<render::Shot> warm, shots;
  for (int f = 0; f < b.o.warmup; ++f)
    warm.push_back({frame_time(b.a.clip, f), dir / ("warm_" + std::to_string(f) + ".png")});
  for (int f = 0; f < b.o.frames; ++f)
    shots.push_back({frame_time(b.a.clip, b.o.warmup + f), dir / ("frame_" + std::to_string(f) + ".png")});
  const render::CaptureOptions co{.progress = false, .effort = assets::PngEffort::Fast};
  render::capture(b.ctx, full, b.a.clip, warm, co);
  const render::CaptureStats st = render::capture(b.ctx, full, b.a.clip, shots, co);
  if (!b.o.keep)
    std::filesystem::remove_all(dir);
  else
    std::printf("capture frames kept in %s\n", dir.c_str());
  return {"capture: render+readback+PNG", 1e3 * st.seconds / st.frames, 1e6 * st.cpu_seconds_median,
          full.triangles_per_frame()};
}

// Bare: the skull mesh only, repeated to the full scene's triangle count, one texture, one fence.
Result bare_case(const Bench& b, std::uint64_t scene_tris) {
  const assets::Mesh& skull_mesh = b.a.scene.meshes.back();  // make_quat_demo_scene puts the skull last
  render::Scene bare;
  bare.meshes.push_back(skull_mesh);
  bare.textures = {"white"};
  bare.materials = {b.a.scene.materials.back()};
  bare.materials[0].texture = 0;
  bare.ambient = b.a.scene.ambient;
  bare.lights = b.a.scene.lights;
  bare.clear_color = b.a.scene.clear_color;
  const std::uint64_t skull_tris = std::max<std::uint64_t>(1, skull_mesh.indices.size() / 3);
  const std::uint64_t copies =
      std::clamp<std::uint64_t>((scene_tris + skull_tris / 2) / skull_tris, 1, render::kMaxObjects);
  for (std::uint64_t i = 0; i < copies; ++i)
    bare.items.push_back({.mesh = 0, .material = 0, .animated = true});
  render::Renderer r(b.ctx, bare, {assets::solid_image(1, 1, 255, 255, 255)}, b.ro);
  render::OffscreenTarget draw_only(b.ctx, b.ro.extent, nullptr);
  return run_loop("bare: skull x" + std::to_string(copies) + ", 1 fence", r, draw_only, b.a.clip, b.o, true);
}

// results: draw, readback, capture, bare.
void print_results(const Bench& b, const std::vector<Result>& results) {
  const Result& draw = results[0];
  const Result& capture = results[2];
  const Result& bare = results[3];
  std::printf("quatskull bench: %ux%u, msaa %d, %d frames after %d warm-up, %u frames in flight\n",
              b.ro.extent.width, b.ro.extent.height, static_cast<int>(b.ctx.clamp_samples(b.ro.msaa)),
              b.o.frames, b.o.warmup, render::kFramesInFlight);
  std::printf("device: %s (%s)\n", b.ctx.chosen().name.c_str(), b.ctx.chosen().driver.c_str());
  std::printf("%-32s %10s %8s %9s %12s %10s\n", "case", "ms/frame", "fps", "vs draw", "cpu us/frm",
              "triangles");
  for (const Result& r : results)
    std::printf("%-32s %10.3f %8.1f %8.2fx %12.1f %10llu\n", r.name.c_str(), r.ms_per_frame,
                1e3 / r.ms_per_frame, r.ms_per_frame / draw.ms_per_frame, r.cpu_us,
                static_cast<unsigned long long>(r.triangles));
  const double scene_vs_bare = draw.ms_per_frame / bare.ms_per_frame;
  const double capture_rate = draw.ms_per_frame / capture.ms_per_frame;
  const double cpu_us = std::max({results[0].cpu_us, results[1].cpu_us});
  std::printf("full scene / bare frame time: %.2fx (target <= 1.10) %s\n", scene_vs_bare,
              scene_vs_bare <= 1.10 ? "ok" : "MISSED");
  std::printf("capture rate / draw-only rate: %.2f (target >= 0.90) %s\n", capture_rate,
              capture_rate >= 0.90 ? "ok" : "MISSED");
  std::printf("cpu per frame (update+record+submit, median): %.1f us (target <= 100) %s\n", cpu_us,
              cpu_us <= 100.0 ? "ok" : "MISSED");
}

int run_bench(const BenchCliOptions& o) {
  if (o.gpu.list_devices) return run_with_gpu(o.gpu, nullptr);
  const SceneAssets a = load_scene_assets(o.scene);
  return run_with_gpu(o.gpu, [&](gpu::Context& ctx) {
    const render::RendererOptions ro = renderer_options(o.scene);
    const Bench b{ctx, a, ro, o};
    std::vector<Result> results;
    {
      render::Renderer full(ctx, a.scene, a.textures, ro);  // draw, then readback, on one renderer
      results.push_back(draw_case(b, full));
      results.push_back(readback_case(b, full));
    }
    results.push_back(capture_case(b));
    results.push_back(bare_case(b, results[0].triangles));
    print_results(b, results);
    return static_cast<int>(kExitOk);
  });
}

}  // namespace

Command add_bench_command(CLI::App& app) {
  auto opt = std::make_shared<BenchCliOptions>();
  Command c;
  c.sub = app.add_subcommand(
      "bench",
      "Measure headless frame times: bare skull draw vs full scene, with readback, and the "
      "PNG capture path.\nExit codes: 0 ok, 1 bad input, 2 usage error, 3 no usable Vulkan device.");
  c.sub->add_option("--frames", opt->frames, "Measured frames per case")
      ->capture_default_str()
      ->check(number_check(1, 100000, NumberKind::Integer, "N"));
  c.sub->add_option("--warmup", opt->warmup, "Unmeasured frames before each case")
      ->capture_default_str()
      ->check(number_check(0, 10000, NumberKind::Integer, "N"));
  c.sub->add_flag("--keep", opt->keep, "Keep the capture case's PNG files (the path is printed)");
  add_scene_options(*c.sub, opt->scene);
  add_gpu_options(*c.sub, opt->gpu);
  c.run = [opt] { return run_bench(*opt); };
  return c;
}

}  // namespace qs::app
