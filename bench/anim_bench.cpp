// Sampling cost per pose → world matrix: the original's approach (baseline, written here) side by side
// with quatskull's Sampler, on the same clips and the same time sequences; and the window's own
// per-frame call (LiveKeyframes::world) on the shipped clip at a 60 Hz window's frame times.
//
//   build/bench/anim_bench --benchmark_counters_tabular=true
//
// Baseline = QuatApp/BoneAnimation::Interpolate: linear scan over all keys from the start, lerp,
// XMQuaternionSlerp (per-sample dot, sign flip, sqrt, atan2 and two sines), then
// XMMatrixAffineTransformation as matrix products S·R·T.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "anim/clip.h"
#include "app/core/live_keyframes.h"
#include "app/core/window_state.h"
#include "book_reference.h"

namespace {

using qs::anim::Clip;
using qs::anim::Keyframe;
using qs::bench::baseline_interpolate;
using qs::math::Quat;

// --- clips and time sequences ----------------------------------------------------------------------
Clip clip_with_keys(int n) {
  if (n == 5) return qs::anim::default_clip();
  std::mt19937 gen(42);
  std::uniform_real_distribution<float> u(-1, 1);
  std::vector<Keyframe> keys;
  for (int i = 0; i < n; ++i) {
    Keyframe k;
    k.time = 0.1f * float(i);  // 3000 keys → a 300 s clip
    k.translation = {u(gen) * 10, u(gen) * 10, u(gen) * 10};
    k.scale = glm::vec3(0.5f + 0.25f * u(gen));
    k.rotation = qs::math::normalize({u(gen), u(gen), u(gen), u(gen)});
    keys.push_back(k);
  }
  return Clip::build(std::move(keys));
}

enum class Order { Forward60Hz, Random };

std::vector<float> times_for(const Clip& c, Order order) {
  std::vector<float> ts;
  if (order == Order::Forward60Hz) {
    for (double t = c.start_time(); t < c.end_time(); t += 1.0 / 60) ts.push_back(float(t));
  } else {
    std::mt19937 gen(7);
    std::uniform_real_distribution<float> u(c.start_time(), c.end_time());
    for (int i = 0; i < 4096; ++i) ts.push_back(u(gen));
  }
  return ts;
}

// One sample per iteration, cycling through `ts`; `sample(t)` returns the world matrix.
template <class Sample>
void measure(benchmark::State& state, const std::vector<float>& ts, Sample&& sample) {
  std::size_t i = 0;
  for (auto _ : state) {
    const float t = ts[i];
    if (++i == ts.size()) i = 0;
    glm::mat4 m = sample(t);
    benchmark::DoNotOptimize(m);
  }
  state.SetItemsProcessed(state.iterations());
}

void run(benchmark::State& state, bool ours, int keys, Order order) {
  const Clip clip = clip_with_keys(keys);
  const std::vector<Keyframe> raw(clip.keys().begin(), clip.keys().end());
  qs::anim::Sampler sampler(clip);
  measure(state, times_for(clip, order),
          [&](float t) { return ours ? sampler.sample_world(t) : baseline_interpolate(raw, t); });
}

// The times a window running at 60 Hz samples: its PlaybackClock, set up as the window sets it up
// (follow_clip, restart), advanced by 1/60 s per frame over three loops of the clip, so the wrap from
// the end back to the start is in the sequence as often as in the window.
std::vector<float> window_times(const Clip& clip) {
  qs::app::WindowState s;
  qs::app::follow_clip(s, clip);
  s.clock.restart();
  std::vector<float> ts;
  const int frames = static_cast<int>(3 * 60 * clip.duration());
  for (int f = 0; f < frames; ++f) {
    s.clock.advance(1.0 / 60);
    ts.push_back(s.clock.time());
  }
  return ts;
}

// `ours`: exactly the window's per-frame call, LiveKeyframes::world (its ClipPlayer's cursor sampler), on
// assets/animations/skull.json loaded the way the window loads it. Baseline: the original's per-sample
// work on the same keys and times.
void window_frame(benchmark::State& state, bool ours) {
  qs::app::LiveKeyframes keys(QS_SKULL_JSON, nullptr);
  const std::vector<Keyframe> raw(keys.clip().keys().begin(), keys.clip().keys().end());
  measure(state, window_times(keys.clip()),
          [&](float t) { return ours ? keys.world(t) : baseline_interpolate(raw, t); });
}

// Tracks of different lengths over the same 300 s (a glTF-style clip: translation 5 keys, rotation
// 3000, scale 50), so each track has its own cursor and search. No baseline: the original has one key
// list; compare with quatskull_3000keys_* (three tracks sharing 3000 key times).
Clip clip_with_track_lengths(int nt, int nr, int ns) {
  std::mt19937 gen(43);
  std::uniform_real_distribution<float> u(-1, 1);
  qs::anim::Tracks tr;
  const auto times = [](int n) {
    std::vector<float> ts;
    for (int i = 0; i < n; ++i) ts.push_back(300.0f * float(i) / float(n - 1));
    return ts;
  };
  tr.translation.times = times(nt);
  tr.rotation.times = times(nr);
  tr.scale.times = times(ns);
  for (int i = 0; i < nt; ++i) tr.translation.values.push_back({u(gen) * 10, u(gen) * 10, u(gen) * 10});
  for (int i = 0; i < nr; ++i)
    tr.rotation.values.push_back(qs::math::normalize({u(gen), u(gen), u(gen), u(gen)}));
  for (int i = 0; i < ns; ++i) tr.scale.values.push_back(glm::vec3(0.5f + 0.25f * u(gen)));
  tr.translation.interpolation.assign(nt, qs::anim::Interpolation::Linear);
  tr.rotation.interpolation.assign(nr, qs::anim::Interpolation::Linear);
  tr.scale.interpolation.assign(ns, qs::anim::Interpolation::Linear);
  return Clip::from_tracks(std::move(tr));
}

void run_tracks(benchmark::State& state, Order order) {
  const Clip clip = clip_with_track_lengths(5, 3000, 50);
  const std::vector<float> ts = times_for(clip, order);
  qs::anim::Sampler sampler(clip);
  measure(state, ts, [&](float t) { return sampler.sample_world(t); });
}

// The shipped clip's keys made cubic (Catmull-Rom translation and scale, SQUAD rotation). No baseline:
// the original has no cubic; compare with quatskull_5keys_forward (the same keys, linear).
void run_cubic(benchmark::State& state, Order order) {
  const Clip linear = qs::anim::default_clip();
  std::vector<Keyframe> keys(linear.keys().begin(), linear.keys().end());
  for (Keyframe& k : keys) k.interpolation = qs::anim::Interpolation::Cubic;
  const Clip clip = Clip::build(std::move(keys));
  qs::anim::Sampler sampler(clip);
  measure(state, times_for(clip, order), [&](float t) { return sampler.sample_world(t); });
}

}  // namespace

// Pairs: baseline first, quatskull second, same clip and times. Compare ns per iteration (= per sample).
BENCHMARK_CAPTURE(run, baseline_5keys_forward, false, 5, Order::Forward60Hz);
BENCHMARK_CAPTURE(run, quatskull_5keys_forward, true, 5, Order::Forward60Hz);
BENCHMARK_CAPTURE(run_cubic, quatskull_5keys_cubic_forward, Order::Forward60Hz);
BENCHMARK_CAPTURE(run, baseline_3000keys_forward, false, 3000, Order::Forward60Hz);
BENCHMARK_CAPTURE(run, quatskull_3000keys_forward, true, 3000, Order::Forward60Hz);
BENCHMARK_CAPTURE(run, baseline_3000keys_random, false, 3000, Order::Random);
BENCHMARK_CAPTURE(run, quatskull_3000keys_random, true, 3000, Order::Random);
BENCHMARK_CAPTURE(run_tracks, quatskull_tracks_5_3000_50_forward, Order::Forward60Hz);
BENCHMARK_CAPTURE(run_tracks, quatskull_tracks_5_3000_50_random, Order::Random);
BENCHMARK_CAPTURE(window_frame, baseline_window_skull_json_60hz, false);
BENCHMARK_CAPTURE(window_frame, quatskull_window_skull_json_60hz, true);

BENCHMARK_MAIN();
