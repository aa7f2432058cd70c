// `quatskull render`: headless capture of one frame (--time) or a fixed-timestep sequence (--frames)
// to PNG. Never touches GLFW, works without DISPLAY.
#include <unistd.h>

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "anim/playback.h"
#include "app/cli/commands.h"
#include "app/core/exit_codes.h"
#include "app/core/gpu_run.h"
#include "app/core/scene_assets.h"
#include "render/capture.h"

namespace qs::app {
namespace {

struct RenderCliOptions {
  GpuCliOptions gpu;
  SceneCliOptions scene;
  double time = 0.0;
  std::string frames;  // "START:END:STEP"
  double fps = kDefaultFps;
  std::string out;
  bool print_driver_key = false;
};

constexpr long long kMaxSequenceFrames = 1000000;

struct FrameRange {
  long long start = 0, end = 0, step = 1;
};

bool parse_frames(const std::string& s, FrameRange& r) {
  long long v[3];
  const char* p = s.c_str();
  for (int i = 0; i < 3; ++i) {
    char* end = nullptr;
    if (*p < '0' || *p > '9') return false;
    v[i] = std::strtoll(p, &end, 10);
    if (end == p || v[i] > 100000000) return false;
    p = end;
    if (i < 2 && *p++ != ':') return false;
  }
  if (*p != '\0' || v[2] <= 0 || v[1] <= v[0]) return false;
  // At most kMaxSequenceFrames images (a million 800x600 PNGs is already ~400 GB): the shot list is
  // built up front, so an absurd range must be refused, not allocated.
  if ((v[1] - v[0] + v[2] - 1) / v[2] > kMaxSequenceFrames) return false;
  r = {v[0], v[1], v[2]};
  return true;
}

const CLI::Validator kFramesFormat(
    [](std::string& s) -> std::string {
      FrameRange r;
      return parse_frames(s, r) ? ""
                                : "expected START:END:STEP with 0 <= START < END, STEP > 0 and at most " +
                                      std::to_string(kMaxSequenceFrames) + " frames, got '" + s + "'";
    },
    "START:END:STEP");

std::string frame_name(std::size_t i) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "frame_%04zu.png", i);
  return buf;
}

int run_render(const RenderCliOptions& o) {
  if (o.gpu.list_devices) return run_with_gpu(o.gpu, nullptr);
  if (o.print_driver_key)
    return run_with_gpu(o.gpu, [](gpu::Context& ctx) {
      std::printf("%s\n", ctx.driver_key().c_str());
      return static_cast<int>(kExitOk);
    });
  if (o.out.empty()) {
    std::fprintf(stderr, "quatskull render: --out is required (a .png file, or a directory with --frames)\n");
    return kExitUsage;
  }
  SceneAssets a = load_scene_assets(o.scene);
  const anim::Clip& clip = a.clip;
  std::vector<render::Shot> shots;
  if (!o.frames.empty()) {
    FrameRange r;
    parse_frames(o.frames, r);
    const std::filesystem::path dir(o.out);
    std::filesystem::create_directories(dir);
    std::size_t i = 0;
    for (long long f = r.start; f < r.end; f += r.step)
      shots.push_back({anim::fixed_step_time(f, 1.0 / o.fps, clip.start_time(), clip.end_time(), clip.loop()),
                       dir / frame_name(i++)});
  } else {
    shots.push_back({anim::wrap_time(o.time, clip.start_time(), clip.end_time(), clip.loop()), o.out});
  }
  return run_with_gpu(o.gpu, [&](gpu::Context& ctx) {
    const render::RendererOptions ro = renderer_options(o.scene);
    render::Renderer renderer(ctx, std::move(a.scene), a.textures, ro);
    if (renderer.samples() != ro.msaa)
      std::fprintf(stderr, "note: --msaa %u is not supported by this device; using %d\n", ro.msaa,
                   static_cast<int>(renderer.samples()));
    // Sequences trade ~12% file size for ~5x faster PNG encoding, so writing keeps up with rendering.
    const bool sequence = !o.frames.empty();
    render::capture(ctx, renderer, clip, shots,
                    {.progress = sequence && isatty(STDERR_FILENO),
                     .effort = sequence ? assets::PngEffort::Fast : assets::PngEffort::Small});
    return static_cast<int>(kExitOk);
  });
}

}  // namespace

Command add_render_command(CLI::App& app) {
  auto opt = std::make_shared<RenderCliOptions>();
  Command c;
  c.sub = app.add_subcommand(
      "render",
      "Render the scene headless (no window, no DISPLAY needed) to PNG.\n"
      "  one frame:  quatskull render --time 2.5 --out frame.png\n"
      "  sequence:   quatskull render --frames 0:480:10 --out DIR   (DIR/frame_0000.png, frame_0001.png, "
      "...)\n"
      "Times wrap into the clip when it loops. Exit codes: 0 ok, 1 bad input or validation messages,\n"
      "2 usage error, 3 no usable Vulkan device.");
  c.sub->add_option("--time", opt->time, "Animation time in seconds for a single frame")
      ->check(seconds_check());
  c.sub
      ->add_option("--frames", opt->frames,
                   "Frame numbers START:END:STEP (END exclusive) at a fixed timestep of 1/--fps seconds")
      ->check(kFramesFormat)
      ->excludes("--time");
  c.sub->add_option("--fps", opt->fps, "Simulation rate for --frames")
      ->capture_default_str()
      ->check(number_check(1, 10000, NumberKind::Real, "FPS"));
  c.sub->add_option("-o,--out", opt->out, "Output PNG file, or directory with --frames");
  c.sub->add_flag(
      "--print-driver-key", opt->print_driver_key,
      "Print the driver key that golden images are stored under (e.g. lvp-mesa22.3.6-llvm15), then exit");
  add_scene_options(*c.sub, opt->scene);
  add_gpu_options(*c.sub, opt->gpu);
  c.run = [opt] { return run_render(*opt); };
  return c;
}

}  // namespace qs::app
