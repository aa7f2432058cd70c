// `quatskull bench`: frame times of the headless renderer, side by side in one process, so that the
// ratios hold on a busy machine (app/core/frame_bench.h runs the cases interleaved in rounds):
//   full      every object drawn every frame (--no-static-cache), nothing read back: the baseline;
//   cached    the static layer copied in, only the skull drawn;
//   readback  cached plus each frame copied into host memory and read on the CPU;
//   capture   the `render --frames` path: readback + PNG files on the worker thread;
//   encode    PNG encoding + file writes of the same frames on one thread, no rendering;
// and with a skinned --model (issue 22) the pair unskinned / skinned (frame_bench.h).
// Printed: median ms/frame over the rounds with the range, and the median (min-max) of each round's
// ratio to the case's named baseline; `--json` prints the same, every round included, as JSON.
#include <unistd.h>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "app/cli/commands.h"
#include "app/core/exit_codes.h"
#include "app/core/frame_bench.h"
#include "app/core/gpu_run.h"
#include "app/core/json_out.h"
#include "app/core/scene_assets.h"

namespace qs::app {
namespace {

// The encode case keeps one round's frames in memory: --frames x --size is refused above this.
constexpr double kMaxRoundMegabytes = 2048.0;

struct BenchCliOptions {
  GpuCliOptions gpu;
  SceneCliOptions scene;
  int frames = 10;
  int rounds = 5;
  int warmup = 10;
  bool keep = false;
  bool json = false;
};

// A fresh directory for the PNG cases, removed afterwards unless --keep.
struct TempDir {
  std::filesystem::path path;
  bool keep = false;
  TempDir() {
    char tmpl[] = "/tmp/quatskull-bench-XXXXXX";
    if (!mkdtemp(tmpl)) throw std::runtime_error("cannot create a temporary directory in /tmp");
    path = tmpl;
  }
  ~TempDir() {
    std::error_code ec;
    if (!keep) std::filesystem::remove_all(path, ec);
  }
};

std::string spread_json(const std::vector<double>& v) {
  if (v.empty()) return "null";
  const Spread s = spread(v);
  return json::object({{"median", json::num(s.median)},
                       {"min", json::num(s.min)},
                       {"max", json::num(s.max)},
                       {"rounds", json::array(v, [](double x) { return json::num(x); })}});
}

std::string to_json(const gpu::Context& ctx, const FrameBenchReport& r, const BenchCliOptions& o) {
  const auto bench_case = [](const FrameBenchCase& c) {
    const bool has_cpu = c.name != "encode";
    return json::object({{"name", json::str(c.name)},
                         {"what", json::str(c.what)},
                         {"baseline", c.baseline.empty() ? "null" : json::str(c.baseline)},
                         {"ms_per_frame", spread_json(c.ms_per_frame)},
                         {"ratio", spread_json(c.ratio)},
                         {"cpu_us", has_cpu ? spread_json(c.cpu_us) : "null"},
                         {"process_cpu_ms_per_frame", spread_json(c.process_cpu_ms)}});
  };
  return json::document({
      {"width", json::num(std::uint64_t{r.extent.width})},
      {"height", json::num(std::uint64_t{r.extent.height})},
      {"msaa", json::num(std::uint64_t(r.samples))},
      {"frames_in_flight", json::num(std::uint64_t{render::kFramesInFlight})},
      {"frames_per_round", json::num(std::uint64_t(r.chunk))},
      {"rounds", json::num(std::uint64_t(r.rounds))},
      {"warmup", json::num(std::uint64_t(o.warmup))},
      {"static_cache", json::boolean(!o.scene.no_static_cache)},
      {"device", json::str(ctx.chosen().name)},
      {"driver", json::str(ctx.chosen().driver)},
      {"times", json::array(r.times, [](float t) { return json::num(double(t)); })},
      {"cases", json::array(r.cases, bench_case)},
      {"memory", json::object({{"blocks", json::num(std::uint64_t{r.memory.blocks})},
                               {"dedicated_blocks", json::num(std::uint64_t{r.memory.dedicated_blocks})},
                               {"block_bytes", json::num(r.memory.block_bytes)},
                               {"allocations", json::num(std::uint64_t{r.memory.allocations})},
                               {"allocated_bytes", json::num(r.memory.allocated_bytes)},
                               {"memory_priority", json::boolean(ctx.memory_priority())}})},
  });
}

void print_table(const gpu::Context& ctx, const FrameBenchReport& r, const BenchCliOptions& o) {
  std::printf(
      "quatskull bench: %ux%u, msaa %d, %u frames in flight; %d rounds of %d frames per case, "
      "interleaved (order reversed every other round), after %d warm-up frames per case\n",
      r.extent.width, r.extent.height, static_cast<int>(r.samples), render::kFramesInFlight, r.rounds,
      r.chunk, o.warmup);
  std::printf("device: %s (%s)\n", ctx.chosen().name.c_str(), ctx.chosen().driver.c_str());
  std::printf("frames: %zu animation times from %.3f to %.3f s, every round over the whole clip\n",
              r.times.size(), double(r.times.front()), double(r.times.back()));
  std::printf("%-9s %-28s %-44s %-13s %s\n", "case", "ms/frame median (min-max)", "ratio median (min-max)",
              "cpu us/frame", "process cpu ms/frame");
  for (const FrameBenchCase& c : r.cases) {
    const Spread ms = spread(c.ms_per_frame);
    char ms_text[64], ratio_text[96] = "-", cpu_text[32] = "-";
    std::snprintf(ms_text, sizeof ms_text, "%8.2f (%.2f-%.2f)", ms.median, ms.min, ms.max);
    if (!c.ratio.empty()) {
      const Spread q = spread(c.ratio);
      std::snprintf(ratio_text, sizeof ratio_text, "%.2fx (%.2f-%.2f) vs %s", q.median, q.min, q.max,
                    c.baseline.c_str());
    }
    if (c.name != "encode") std::snprintf(cpu_text, sizeof cpu_text, "%.1f", spread(c.cpu_us).median);
    const Spread p = spread(c.process_cpu_ms);
    std::printf("%-9s %-28s %-44s %-13s %.2f (%.2f-%.2f)\n", c.name.c_str(), ms_text, ratio_text, cpu_text,
                p.median, p.min, p.max);
  }
  for (const FrameBenchCase& c : r.cases) std::printf("  %-9s %s\n", c.name.c_str(), c.what.c_str());
  std::printf(
      "cpu us/frame: update + record + submit on the calling thread; process cpu: every thread of "
      "this process (lavapipe's, the PNG worker's) per frame\n");
}

int run_bench(const BenchCliOptions& o) {
  if (o.gpu.list_devices) return run_with_gpu(o.gpu, nullptr);
  const VkExtent2D e = parse_size(o.scene.size);
  const double megabytes = double(o.frames) * e.width * e.height * 4 / (1024.0 * 1024.0);
  if (megabytes > kMaxRoundMegabytes) {
    std::fprintf(
        stderr,
        "quatskull bench: --frames %d at %ux%u would keep %.0f MB of frames in memory for the encode "
        "case (at most %.0f MB): use fewer --frames or a smaller --size\n",
        o.frames, e.width, e.height, megabytes, kMaxRoundMegabytes);
    return kExitUsage;
  }
  const SceneAssets a = load_scene_assets(o.scene);
  return run_with_gpu(o.gpu, [&](gpu::Context& ctx) {
    TempDir dir;
    dir.keep = o.keep;
    const FrameBenchReport r = run_frame_bench(ctx, a.scene, a.textures, a.clip, renderer_options(o.scene),
                                               {.chunk = o.frames,
                                                .rounds = o.rounds,
                                                .warmup = o.warmup,
                                                .static_cache = !o.scene.no_static_cache,
                                                .dir = dir.path,
                                                .palette = palette_source(a),
                                                .skin = a.skin_mode});
    if (o.json)
      std::fputs(to_json(ctx, r, o).c_str(), stdout);
    else
      print_table(ctx, r, o);
    if (o.keep) std::fprintf(stderr, "bench: PNG files kept in %s\n", dir.path.c_str());
    return static_cast<int>(kExitOk);
  });
}

}  // namespace

Command add_bench_command(CLI::App& app) {
  auto opt = std::make_shared<BenchCliOptions>();
  Command c;
  c.sub = app.add_subcommand(
      "bench",
      "Measure headless frame times side by side: full scene, static-layer cache, readback, the PNG "
      "capture path and PNG encoding alone, interleaved in rounds; medians and ratios to baselines.\n"
      "Exit codes: 0 ok, 1 bad input, 2 usage error, 3 no usable Vulkan device.");
  c.sub->add_option("--frames", opt->frames, "Frames per case in each round")
      ->capture_default_str()
      ->check(number_check(1, 100000, NumberKind::Integer, "N"));
  c.sub->add_option("--rounds", opt->rounds, "Measured rounds (every case once per round)")
      ->capture_default_str()
      ->check(number_check(1, 1000, NumberKind::Integer, "N"));
  c.sub->add_option("--warmup", opt->warmup, "Unmeasured frames per case before the first round")
      ->capture_default_str()
      ->check(number_check(0, 10000, NumberKind::Integer, "N"));
  c.sub->add_flag("--json", opt->json,
                  "Print the results as JSON (every round's figures) instead of a table");
  c.sub->add_flag("--keep", opt->keep, "Keep the capture and encode cases' PNG files (the path is printed)");
  add_scene_options(*c.sub, opt->scene);
  add_gpu_options(*c.sub, opt->gpu);
  c.run = [opt] { return run_bench(*opt); };
  return c;
}

}  // namespace qs::app
