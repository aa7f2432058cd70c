// A whole skeleton per frame: sampling every joint, composing the hierarchy and building the skin
// palette for a 58-joint skeleton (the size of Luna's soldier; a synthetic rig of our own, ~76 keys per
// bone at 60 keys a second), against the book's way in the same run (per-bone linear key scan,
// XMQuaternionSlerp, S·R·T matrix products, full 4x4 products for toRoot and offset · toRoot).
//
//   build/bench/skeleton_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//
// Each iteration evaluates all 58 joints at the next time of a 60 Hz clock that loops over the clip;
// "per_joint" is the time per iteration divided by 58.
#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <random>
#include <vector>

#include <glm/gtc/matrix_inverse.hpp>

#include "anim/skeleton.h"
#include "book_reference.h"

namespace {

using qs::anim::Keyframe;

constexpr std::size_t kJoints = 58;

// A humanoid-like tree: hips, a spine of 4 with neck and head, two arms (clavicle, upper arm, 2 twist
// bones, forearm, hand, 5 fingers of 3), two legs (thigh, shin, foot, toe) and 2 extra head bones: 58.
std::vector<int> soldier_sized_parents() {
  std::vector<int> p = {-1};
  const auto chain = [&](int from, int n) {
    for (int i = 0; i < n; ++i) {
      p.push_back(from);
      from = static_cast<int>(p.size()) - 1;
    }
    return from;
  };
  const int chest = chain(0, 4);
  const int head = chain(chest, 2);
  chain(head, 1);
  chain(head, 1);
  for (int side = 0; side < 2; ++side) {
    const int hand = chain(chest, 6);
    for (int f = 0; f < 5; ++f) chain(hand, 3);
  }
  for (int side = 0; side < 2; ++side) chain(0, 4);
  return p;  // 1 + 4 + 2 + 2 + 2·(6 + 15) + 2·4 = 59: the last toe is left out below
}

struct Rig {
  qs::anim::Skeleton skeleton;
  qs::anim::Skin skin;
  qs::anim::SkeletalAnimation anim;
  std::vector<std::vector<Keyframe>> keys;  // the same keys for the reference
  std::vector<int> parents;
  std::vector<glm::mat4> offsets;
};

// 76 keys a bone (75 or 73 for a few, as the soldier's), smooth random motion at 60 keys a second.
std::vector<Keyframe> bone_keys(std::mt19937& gen, std::size_t bone) {
  std::uniform_real_distribution<float> u(-1, 1);
  const int n = bone % 11 == 5 ? 75 : bone % 17 == 3 ? 73 : 76;
  const glm::vec3 offset(u(gen) * 0.3f, 0.2f + 0.1f * u(gen), u(gen) * 0.3f);
  glm::vec3 axis = glm::normalize(glm::vec3(u(gen), u(gen), u(gen)));
  std::vector<Keyframe> keys;
  for (int i = 0; i < n; ++i) {
    Keyframe k;
    k.time = float(i) / 60.0f;
    k.translation = offset + 0.01f * glm::vec3(u(gen), u(gen), u(gen));
    axis = glm::normalize(axis + 0.2f * glm::vec3(u(gen), u(gen), u(gen)));
    k.rotation = qs::math::from_axis_angle(axis, 0.8f * std::sin(0.1f * float(i)) + 0.1f * u(gen));
    keys.push_back(k);
  }
  return keys;
}

Rig make_rig() {
  Rig r;
  r.parents = soldier_sized_parents();
  r.parents.resize(kJoints);
  std::mt19937 gen(58);
  std::vector<qs::anim::Joint> joints;
  for (std::size_t b = 0; b < kJoints; ++b) {
    r.keys.push_back(bone_keys(gen, b));
    r.anim.joints.push_back(qs::anim::Clip::build(r.keys.back()));
    joints.push_back({"bone" + std::to_string(b), r.parents[b], {}});
  }
  r.skeleton = qs::anim::Skeleton::build(std::move(joints));
  // Offsets: the inverse of each bone's world matrix at the first key (the bind pose).
  std::vector<glm::mat4> bind(kJoints);
  for (std::size_t b = 0; b < kJoints; ++b) {
    const glm::mat4 local = qs::bench::baseline_interpolate(r.keys[b], 0.0f);
    bind[b] = r.parents[b] < 0 ? local : bind[static_cast<std::size_t>(r.parents[b])] * local;
    r.offsets.push_back(glm::inverse(bind[b]));
  }
  std::vector<std::uint32_t> all(kJoints);
  for (std::size_t b = 0; b < kJoints; ++b) all[b] = static_cast<std::uint32_t>(b);
  r.skin = qs::anim::Skin::build(all, r.offsets, kJoints);
  return r;
}

// A 60 Hz clock over three loops of the clip, wrapping to 0 past its end (the demo loops Take1).
std::vector<float> frame_times(float end) {
  std::vector<float> ts;
  for (int f = 0; f < 3 * 80; ++f) ts.push_back(std::fmod(float(f) / 60.0f, end));
  return ts;
}

// The book: GetFinalTransforms with BoneAnimation::Interpolate per bone.
void reference(const Rig& r, float t, std::array<glm::mat4, kJoints>& to_root,
               std::array<glm::mat4, kJoints>& final) {
  for (std::size_t b = 0; b < kJoints; ++b) {
    const glm::mat4 to_parent = qs::bench::baseline_interpolate(r.keys[b], t);
    to_root[b] = r.parents[b] < 0 ? to_parent : to_root[static_cast<std::size_t>(r.parents[b])] * to_parent;
  }
  for (std::size_t b = 0; b < kJoints; ++b) final[b] = to_root[b] * r.offsets[b];
}

enum class Mode { Reference, Cursors, Stateless };

void skeleton(benchmark::State& state, Mode mode) {
  const Rig r = make_rig();
  const std::vector<float> ts = frame_times(r.anim.end_time());
  std::array<qs::anim::Pose, kJoints> locals;
  std::array<glm::mat4, kJoints> world, palette, ref_world, ref_palette;
  std::array<std::array<std::size_t, 3>, kJoints> cursors{};
  // Both ways must give the same palette, or the comparison means nothing.
  for (float t : ts) {
    qs::anim::sample_locals(r.skeleton, r.anim, t, locals);
    qs::anim::compose_world(r.skeleton, locals, world);
    qs::anim::skin_palette(r.skin, world, palette);
    reference(r, t, ref_world, ref_palette);
    for (std::size_t b = 0; b < kJoints; ++b)
      for (int c = 0; c < 4; ++c)
        for (int k = 0; k < 4; ++k)
          if (std::fabs(palette[b][c][k] - ref_palette[b][c][k]) > 1e-4f)
            state.SkipWithError("palettes differ");
  }
  std::size_t i = 0;
  for (auto _ : state) {
    const float t = ts[i];
    if (++i == ts.size()) i = 0;
    if (mode == Mode::Reference) {
      reference(r, t, ref_world, ref_palette);
      benchmark::DoNotOptimize(ref_palette.data());
      continue;
    }
    if (mode == Mode::Cursors)
      qs::anim::sample_locals(r.skeleton, r.anim, t, locals, cursors);
    else
      qs::anim::sample_locals(r.skeleton, r.anim, t, locals);
    qs::anim::compose_world(r.skeleton, locals, world);
    qs::anim::skin_palette(r.skin, world, palette);
    benchmark::DoNotOptimize(palette.data());
  }
  state.counters["per_joint"] = benchmark::Counter(
      double(kJoints), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

}  // namespace

BENCHMARK_CAPTURE(skeleton, book_reference_58_joints, Mode::Reference);
BENCHMARK_CAPTURE(skeleton, quatskull_58_joints_cursors, Mode::Cursors);
BENCHMARK_CAPTURE(skeleton, quatskull_58_joints_stateless, Mode::Stateless);

BENCHMARK_MAIN();
