#include "app/core/frame_bench.h"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <functional>
#include <optional>

#include "media/png_encode.h"
#include "media/png_writer.h"
#include "render/capture.h"
#include "render/offscreen_target.h"

namespace qs::app {
namespace {

using render::OffscreenTarget;
using render::Renderer;
using render::RendererOptions;
using render::Target;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

double process_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

struct Chunk {
  double seconds = 0.0;
  double cpu_us = 0.0;  // median of the chunk's frames
};
using RunChunk = std::function<Chunk(const std::vector<float>& times)>;

// A skinned mesh's palette per time (unset: none) and its skinning.
struct SkinSource {
  std::function<std::span<const glm::mat4>(float)> palette;
  render::SkinMode mode = render::SkinMode::kLbs;
};

// Draws `times` in order with frames in flight; the device is idle before and after.
Chunk draw_chunk(Renderer& r, Target& target, const anim::Clip& clip, const std::vector<float>& times,
                 const SkinSource& skin = {}) {
  std::vector<double> cpu;
  anim::Sampler sampler(clip);  // a chunk's times run forward, as in a sequence
  const Clock::time_point t0 = Clock::now();
  for (std::size_t i = 0; i < times.size(); ++i) {
    render::FrameInput in{times[i], sampler.sample_world(times[i]), i};
    if (skin.palette) in.palette = skin.palette(times[i]);
    in.skin = skin.mode;
    r.render_frame(target, in);
    cpu.push_back(r.last_cpu_seconds());
  }
  r.finish(target);
  return {seconds_since(t0), 1e6 * spread(cpu).median};
}

// Round k's times: chunk frames evenly over the clip, shifted by k / rounds of a step, so every chunk
// sees near and far skull and the rounds together sample the loop chunk * rounds times.
std::vector<std::vector<float>> round_times(const anim::Clip& clip, int chunk, int rounds) {
  std::vector<std::vector<float>> out(static_cast<std::size_t>(rounds));
  const double step = double(clip.duration()) / chunk;
  for (int k = 0; k < rounds; ++k)
    for (int i = 0; i < chunk; ++i)
      out[k].push_back(clip.start_time() + float(step * (i + double(k) / rounds)));
  return out;
}

// The frames the encode case compresses in a round, rendered before the round (cached renderer +
// readback, unmeasured): the same pixels the other cases draw, one round's worth in memory.
std::vector<assets::Image> render_frames(const gpu::Context& ctx, Renderer& r, const anim::Clip& clip,
                                         const std::vector<float>& times, const SkinSource& skin) {
  std::vector<assets::Image> frames(times.size());
  OffscreenTarget target(ctx, r.extent(), [&](std::uint64_t tag, const std::uint8_t* rgba, VkExtent2D e) {
    frames[tag] = {e.width, e.height,
                   std::vector<std::uint8_t>(rgba, rgba + std::size_t(e.width) * e.height * 4)};
  });
  draw_chunk(r, target, clip, times, skin);
  return frames;
}

enum CaseId : std::size_t { kFull, kCached, kReadback, kCapture, kEncode, kUnskinned, kSkinned, kCaseCount };

// The scene without its skin: the skinned mesh drawn rigid, in its bind pose.
render::Scene without_skin(render::Scene s) {
  s.skin.reset();
  return s;
}

// The renderers, targets and frames the cases share. start_round(k), then run(c) for each case.
class Bench {
 public:
  Bench(const gpu::Context& ctx, const render::Scene& scene, const std::vector<assets::Image>& textures,
        const anim::Clip& clip, const RendererOptions& ro, const FrameBenchOptions& o)
      : ctx_(ctx),
        clip_(clip),
        o_(o),
        full_(ctx, scene, textures, with_cache(ro, false)),
        cached_(ctx, scene, textures, with_cache(ro, true)),
        skin_{o.palette, o.skin},
        times_(round_times(clip, o.chunk, o.rounds)),
        draw_only_(ctx, ro.extent, nullptr),
        readback_(ctx, ro.extent, [this](std::uint64_t, const std::uint8_t* px, VkExtent2D e) {
          sink_copy_.assign(px, px + std::size_t(e.width) * e.height * 4);  // the CPU really reads every byte
        }) {
    if (scene.skin) unskinned_.emplace(ctx, without_skin(scene), textures, with_cache(ro, o.static_cache));
  }
  // Cases this bench runs: the unskinned and skinned pair only with a skin.
  std::size_t cases() const { return unskinned_ ? kCaseCount : kUnskinned; }

  const std::vector<std::vector<float>>& times() const { return times_; }
  VkSampleCountFlagBits samples() const { return full_.samples(); }

  void start_round(std::size_t k) {
    round_ = k;
    frames_.clear();  // before the new ones: one round's frames in memory at a time
    frames_ = render_frames(ctx_, cached_, clip_, times_[k], skin_);
  }
  // Case c on the round's frames.
  Chunk run(std::size_t c) { return run(c, times_[round_], frames_); }
  // Case c on n of the round's frames, taken over and over (the warm-up).
  Chunk warm_up(std::size_t c, std::size_t n) {
    std::vector<float> t;
    std::vector<assets::Image> f;
    for (std::size_t i = 0; i < n; ++i) {
      t.push_back(times_[round_][i % times_[round_].size()]);
      if (c == kEncode) f.push_back(frames_[i % frames_.size()]);
    }
    return run(c, t, f);
  }

 private:
  Chunk run(std::size_t c, const std::vector<float>& t, const std::vector<assets::Image>& frames) {
    switch (c) {
      case kFull:
        return draw_chunk(full_, draw_only_, clip_, t, skin_);
      case kCached:
        return draw_chunk(cached_, draw_only_, clip_, t, skin_);
      case kReadback:
        return draw_chunk(loop(), readback_, clip_, t, skin_);
      case kUnskinned:
        return draw_chunk(*unskinned_, draw_only_, clip_, t);
      case kSkinned:
        return draw_chunk(loop(), draw_only_, clip_, t, skin_);
      case kCapture: {
        std::vector<std::filesystem::path> files;
        for (std::size_t i = 0; i < t.size(); ++i)
          files.push_back(o_.dir / ("capture_" + std::to_string(i) + ".png"));
        media::PngFilesSink sink(std::move(files), media::PngEncoding::kPaethRuns);
        const render::CaptureStats s =
            render::capture(ctx_, loop(), clip_, t, sink, {.palette = skin_.palette, .skin = skin_.mode});
        return {s.seconds, 1e6 * s.cpu_seconds_median};
      }
      default: {
        const Clock::time_point t0 = Clock::now();
        media::PngScratch scratch;  // as the capture's worker keeps one (media/png_writer.h)
        for (std::size_t i = 0; i < frames.size(); ++i)
          media::save_frame_png(o_.dir / ("encode_" + std::to_string(i) + ".png"), frames[i],
                                media::PngEncoding::kPaethRuns, scratch);
        return {seconds_since(t0), 0.0};
      }
    }
  }

  static RendererOptions with_cache(RendererOptions ro, bool cache) {
    ro.static_cache = cache;
    return ro;
  }
  Renderer& loop() { return o_.static_cache ? cached_ : full_; }  // what `render --frames` uses

  const gpu::Context& ctx_;
  const anim::Clip& clip_;
  FrameBenchOptions o_;
  Renderer full_, cached_;
  SkinSource skin_;
  std::optional<Renderer> unskinned_;  // with a skin: the scene without it
  std::vector<std::vector<float>> times_;
  std::size_t round_ = 0;
  std::vector<assets::Image> frames_;  // the encode case's input in this round
  std::vector<std::uint8_t> sink_copy_;
  OffscreenTarget draw_only_, readback_;
};

std::vector<FrameBenchCase> describe_cases(bool static_cache, std::size_t cases) {
  const std::string loop = static_cache ? "cached" : "full";
  std::vector<FrameBenchCase> c(kCaseCount);
  c[kUnskinned] = {
      "unskinned", loop + ", the skinned mesh drawn rigid in its bind pose (no palette)", "", {}, {}, {}};
  c[kSkinned] = {"skinned",   loop + ", the palette computed (anim's jobs) and skinned in the vertex shader",
                 "unskinned", {},
                 {},          {}};
  c[kFull] = {"full", "every object drawn every frame (--no-static-cache), nothing read back", "", {}, {},
              {}};
  c[kCached] = {"cached", "static layer copied in, only the skull drawn, nothing read back", "full", {}, {},
                {}};
  c[kReadback] = {"readback", loop + ", each frame copied to host memory and read", loop, {}, {}, {}};
  c[kCapture] = {"capture",
                 "the render --frames path: " + loop + ", readback, PNG files on the worker thread",
                 "max(" + loop + ", encode)",
                 {},
                 {},
                 {}};
  c[kEncode] = {
      "encode", "PNG encode + file write of the same frames, one thread, no rendering", "cached", {}, {}, {}};
  c.resize(cases);
  return c;
}

// Each round's ratio of every case to its baseline in that round.
void add_ratios(std::vector<FrameBenchCase>& c, bool static_cache) {
  const std::size_t loop = static_cache ? kCached : kFull;
  for (std::size_t k = 0; k < c[kFull].ms_per_frame.size(); ++k) {
    const auto ms = [&](std::size_t id) { return c[id].ms_per_frame[k]; };
    c[kCached].ratio.push_back(ms(kCached) / ms(kFull));
    c[kReadback].ratio.push_back(ms(kReadback) / ms(loop));
    c[kCapture].ratio.push_back(ms(kCapture) / std::max(ms(loop), ms(kEncode)));
    c[kEncode].ratio.push_back(ms(kEncode) / ms(kCached));
    if (c.size() > kSkinned) c[kSkinned].ratio.push_back(ms(kSkinned) / ms(kUnskinned));
  }
}

}  // namespace

Spread spread(std::vector<double> v) {
  if (v.empty()) return {};
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  const double median = n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
  return {median, v.front(), v.back()};
}

FrameBenchReport run_frame_bench(const gpu::Context& ctx, const render::Scene& scene,
                                 const std::vector<assets::Image>& textures, const anim::Clip& clip,
                                 const RendererOptions& renderer, const FrameBenchOptions& o) {
  Bench bench(ctx, scene, textures, clip, renderer, o);
  FrameBenchReport rep{
      renderer.extent, bench.samples(), o.chunk, o.rounds, {}, describe_cases(o.static_cache, bench.cases())};
  for (const std::vector<float>& t : bench.times()) rep.times.insert(rep.times.end(), t.begin(), t.end());
  bench.start_round(0);
  if (o.warmup > 0)
    for (std::size_t c = 0; c < bench.cases(); ++c) bench.warm_up(c, static_cast<std::size_t>(o.warmup));
  for (std::size_t k = 0; k < bench.times().size(); ++k) {
    if (k > 0) bench.start_round(k);
    for (std::size_t j = 0; j < bench.cases(); ++j) {
      const std::size_t c = k % 2 == 0 ? j : bench.cases() - 1 - j;  // alternate the direction
      const double frames = double(bench.times()[k].size()), cpu0 = process_cpu_seconds();
      const Chunk ch = bench.run(c);
      rep.cases[c].process_cpu_ms.push_back(1e3 * (process_cpu_seconds() - cpu0) / frames);
      rep.cases[c].ms_per_frame.push_back(1e3 * ch.seconds / frames);
      rep.cases[c].cpu_us.push_back(ch.cpu_us);
    }
  }
  add_ratios(rep.cases, o.static_cache);
  rep.memory = ctx.allocator().stats();
  return rep;
}

}  // namespace qs::app
