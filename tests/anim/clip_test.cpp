// Clip building, validation, clamping, exact keys, interpolation modes and the world matrix.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "anim/clip.h"
#include "support/errors.h"
#include "support/random_quat.h"

namespace qs::anim {
namespace {

using math::Quat;
using test::QuatNear;
using test::VecNear;

Keyframe key(float t, glm::vec3 p, float s, Quat q, Interpolation i = Interpolation::Linear) {
  return {t, p, glm::vec3(s), q, i};
}

bool pose_equal(const Pose& a, const Keyframe& k) {
  return a.translation == k.translation && a.scale == k.scale && math::equal(a.rotation, k.rotation);
}

const float kDeg = std::numbers::pi_v<float> / 180.0f;

TEST(Clip, DefaultClipIsTheLecturesFiveKeys) {
  const Clip c = default_clip();
  ASSERT_EQ(c.size(), 5u);
  const float times[] = {0, 2, 4, 6, 8};
  const glm::vec3 pos[] = {{-7, 0, 0}, {0, 2, 10}, {7, 0, 0}, {0, 1, -10}, {-7, 0, 0}};
  const float scales[] = {0.25f, 0.5f, 0.25f, 0.5f, 0.25f};
  const glm::vec3 axes[] = {{0, 1, 0}, {1, 1, 2}, {0, 1, 0}, {1, 0, 0}, {0, 1, 0}};
  const float degrees[] = {30, 45, -30, 70, 30};
  for (int i = 0; i < 5; ++i) {
    const Keyframe& k = c.keys()[i];
    EXPECT_EQ(k.time, times[i]);
    EXPECT_EQ(k.translation, pos[i]);
    EXPECT_EQ(k.scale, glm::vec3(scales[i]));
    // Compare with GLM's angleAxis of the normalized axis (independent of our from_axis_angle).
    const glm::quat g = glm::angleAxis(degrees[i] * kDeg, glm::normalize(axes[i]));
    EXPECT_TRUE(QuatNear(k.rotation, math::from_glm(g), 3e-7f)) << i;
  }
  EXPECT_TRUE(c.loop());
  EXPECT_EQ(c.start_time(), 0.0f);
  EXPECT_EQ(c.end_time(), 8.0f);
}

TEST(Clip, ClampsOutsideAndIsExactAtKeys) {
  const Clip c = default_clip();
  const auto keys = c.keys();
  EXPECT_TRUE(pose_equal(c.sample(-1.0f), keys.front()));
  EXPECT_TRUE(pose_equal(c.sample(-1e30f), keys.front()));
  EXPECT_TRUE(pose_equal(c.sample(8.5f), keys.back()));
  EXPECT_TRUE(pose_equal(c.sample(std::numeric_limits<float>::infinity()), keys.back()));
  EXPECT_TRUE(pose_equal(c.sample(std::numeric_limits<float>::quiet_NaN()), keys.front()));
  for (const Keyframe& k : keys) EXPECT_TRUE(pose_equal(c.sample(k.time), k)) << k.time;
}

TEST(Clip, ProbesJustBelowAtAndAboveKeys) {
  const Clip c = default_clip();
  for (std::size_t i = 1; i + 1 < c.size(); ++i) {
    const Keyframe& k = c.keys()[i];
    const float below = std::nextafter(k.time, -1.0f), above = std::nextafter(k.time, 100.0f);
    // Continuous across the key: neighbours within a hair of the key's value.
    EXPECT_TRUE(VecNear(c.sample(below).translation, k.translation, 1e-5f));
    EXPECT_TRUE(VecNear(c.sample(above).translation, k.translation, 1e-5f));
    EXPECT_TRUE(QuatNear(c.sample(below).rotation, k.rotation, 1e-5f));
    EXPECT_TRUE(QuatNear(c.sample(above).rotation, k.rotation, 1e-5f));
    EXPECT_TRUE(pose_equal(c.sample(k.time), k));
  }
}

TEST(Clip, InterpolatesLikeTheLecture) {
  const Clip c = default_clip();
  // t = 1: halfway between key 0 and key 1.
  const Pose p = c.sample(1.0f);
  EXPECT_TRUE(VecNear(p.translation, {-3.5f, 1.0f, 5.0f}, 1e-6f));
  EXPECT_TRUE(VecNear(p.scale, glm::vec3(0.375f), 1e-7f));
  const glm::quat g =
      glm::slerp(math::to_glm(c.keys()[0].rotation), math::to_glm(c.keys()[1].rotation), 0.5f);
  EXPECT_TRUE(QuatNear(p.rotation, math::from_glm(g), 1e-6f));
  EXPECT_TRUE(QuatNear(p.rotation, math::slerp(c.keys()[0].rotation, c.keys()[1].rotation, 0.5f), 1e-6f));
}

TEST(Clip, SlerpMatchesMathSlerpOnRandomKeys) {
  test::Rng rng(3);
  std::vector<Keyframe> keys;
  for (int i = 0; i < 50; ++i)
    keys.push_back(key(float(i), rng.vec(), rng.uniform(0.1f, 2), rng.unit_quat()));
  const Clip c = Clip::build(keys);
  for (int n = 0; n < 5000; ++n) {
    const float t = rng.uniform(0, 49);
    const std::size_t i = std::size_t(t);
    const float u = t - float(i);
    EXPECT_TRUE(
        QuatNear(c.sample(t).rotation, math::slerp(keys[i].rotation, keys[i + 1].rotation, u), 2e-6f));
  }
}

TEST(Clip, ShortestPathBetweenKeys) {
  // Key 1 is the same rotation as +40° about y but stored in the other hemisphere.
  const Quat q0 = math::from_axis_angle({0, 1, 0}, 0.0f);
  const Quat q1 = math::scale(math::from_axis_angle({0, 1, 0}, 40 * kDeg), -1.0f);
  const Clip c = Clip::build({key(0, {}, 1, q0), key(1, {}, 1, q1)});
  EXPECT_NEAR(math::to_axis_angle(c.sample(0.5f).rotation).radians, 20 * kDeg, 1e-6f);
}

TEST(Clip, ZeroOneAndTwoKeys) {
  const Clip empty = Clip::build({});
  EXPECT_TRUE(empty.empty());
  const Pose p = empty.sample(3.0f);
  EXPECT_EQ(p.translation, glm::vec3(0));
  EXPECT_EQ(p.scale, glm::vec3(1));
  EXPECT_TRUE(math::equal(p.rotation, math::identity()));
  EXPECT_EQ(empty.duration(), 0.0f);

  const Keyframe k = key(2, {1, 2, 3}, 0.5f, math::from_axis_angle({0, 0, 1}, 1));
  const Clip one = Clip::build({k});
  for (float t : {-5.0f, 2.0f, 7.0f}) EXPECT_TRUE(pose_equal(one.sample(t), k));
  Sampler s1(one);
  EXPECT_TRUE(pose_equal(s1.sample(2.5f), k));

  const Keyframe k2 = key(4, {3, 2, 1}, 1.5f, math::from_axis_angle({0, 0, 1}, 2));
  const Clip two = Clip::build({k, k2});
  EXPECT_TRUE(VecNear(two.sample(3).translation, {2, 2, 2}, 1e-6f));
  EXPECT_TRUE(VecNear(two.sample(3).scale, glm::vec3(1), 1e-6f));
  EXPECT_NEAR(math::to_axis_angle(two.sample(3).rotation).radians, 1.5f, 1e-6f);
}

TEST(Clip, StepInterpolationHoldsTheKey) {
  const Keyframe a = key(0, {0, 0, 0}, 1, math::identity(), Interpolation::Step);
  const Keyframe b = key(1, {10, 0, 0}, 2, math::from_axis_angle({0, 1, 0}, 1));
  const Keyframe c = key(2, {20, 0, 0}, 3, math::identity());
  const Clip clip = Clip::build({a, b, c});
  EXPECT_TRUE(pose_equal(clip.sample(0.999f), a));
  EXPECT_TRUE(pose_equal(clip.sample(1.0f), b));
  EXPECT_TRUE(VecNear(clip.sample(1.5f).translation, {15, 0, 0}, 1e-6f));  // segment b→c is linear
}

TEST(Clip, RotationsAreNormalizedOnBuild) {
  const Clip c = Clip::build({key(0, {}, 1, {0, 0, 0, 2})});
  EXPECT_TRUE(math::equal(c.keys()[0].rotation, math::identity()));
}

TEST(Clip, RejectsBadKeys) {
  const Quat id = math::identity();
  EXPECT_THROW(Clip::build({key(0, {}, 1, id), key(0, {}, 1, id)}), ClipError);
  EXPECT_THROW(Clip::build({key(1, {}, 1, id), key(0.5f, {}, 1, id)}), ClipError);
  EXPECT_THROW(Clip::build({key(0, {}, 0, id)}), ClipError);
  EXPECT_THROW(Clip::build({key(0, {}, -1, id)}), ClipError);
  EXPECT_THROW(Clip::build({key(0, {}, 1, {0, 0, 0, 0})}), ClipError);
  EXPECT_THROW(Clip::build({key(std::numeric_limits<float>::quiet_NaN(), {}, 1, id)}), ClipError);
  EXPECT_THROW(Clip::build({key(0, {std::numeric_limits<float>::infinity(), 0, 0}, 1, id)}), ClipError);
  // Strictly increasing but only a denormal apart: 1/Δt would be infinite.
  EXPECT_THROW(Clip::build({key(0, {}, 1, id), key(std::numeric_limits<float>::denorm_min(), {}, 1, id)}),
               ClipError);
  try {
    Clip::build({key(0, {}, 1, id), key(2, {}, 1, id), key(4, {}, 1, id), key(4, {}, 1, id)});
    FAIL();
  } catch (const ClipError& e) {
    EXPECT_STREQ(e.what(), "keyframes[3].time: must be greater than keyframes[2].time (4 <= 4)");
  }
  try {  // keys one float ulp apart must not print as equal
    Clip::build({key(std::nextafter(1.0f, 2.0f), {}, 1, id), key(1, {}, 1, id)});
    FAIL();
  } catch (const ClipError& e) {
    EXPECT_STREQ(e.what(), "keyframes[1].time: must be greater than keyframes[0].time (1 <= 1.0000001)");
  }
}

std::string build_error(std::vector<Keyframe> keys) {
  return test::error_of<ClipError>([&] { Clip::build(std::move(keys)); });
}

// Issue 11: translations of ±3e38 passed validation and interpolated to inf.
TEST(Clip, ValuesThatWouldInterpolateToInfinityAreRefused) {
  const Quat id = math::identity();
  EXPECT_EQ(build_error({key(0, {3e38f, 0, 0}, 1, id), key(1, {-3e38f, 0, 0}, 1, id)}),
            "keyframes[0].translation: every component must be within ±8.5070587e+37 (so that interpolation "
            "stays finite)");
  EXPECT_EQ(build_error({key(0, {}, 1, id), key(1, {}, 3e38f, id)}),
            "keyframes[1].scale: every component must be at most 8.5070587e+37 (so that interpolation stays "
            "finite)");
  // A gap between times that overflows float: 1/Δt would be 0 and (t − t0)·0 NaN.
  EXPECT_EQ(build_error({key(-3e38f, {}, 1, id), key(3e38f, {}, 1, id)}),
            "keyframes[1].time: too far from keyframes[0].time (3e+38 - -3e+38 is beyond the float range)");
}

bool finite_pose(const Pose& p) {
  const glm::mat4 m = world_matrix(p);
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      if (!std::isfinite(m[c][r])) return false;
  return std::isfinite(p.rotation.x) && std::isfinite(p.rotation.y) && std::isfinite(p.rotation.z) &&
         std::isfinite(p.rotation.w);
}

// Everything build() accepts samples to finite poses and matrices: the extremes it allows, at the keys,
// just below and above them, and between, with both the stateless sample and the Sampler.
TEST(Clip, ExtremeAcceptedKeysSampleFiniteEverywhere) {
  const float m = kMaxMagnitude;
  const Quat a = math::from_axis_angle({0, 1, 0}, 3.0f), b = math::from_axis_angle({1, 0, 0}, -3.0f);
  const Clip c = Clip::build({key(0, {m, -m, m}, m, a), key(1e-30f, {-m, m, -m}, 1e-30f, b),
                              key(2, {m, m, -m}, m, a), key(3e38f, {-m, -m, m}, m, b)});
  Sampler s(c);
  std::vector<float> times;
  for (const float t : c.times()) {
    times.insert(times.end(),
                 {t, std::nextafter(t, -1.0f), std::nextafter(t, std::numeric_limits<float>::infinity())});
  }
  for (std::size_t i = 0; i + 1 < c.times().size(); ++i) {
    const float t0 = c.times()[i], t1 = c.times()[i + 1];
    for (const float u : {0.001f, 0.25f, 0.5f, 0.75f, 0.999f}) times.push_back(t0 + u * (t1 - t0));
  }
  for (const float t : times) {
    EXPECT_TRUE(finite_pose(c.sample(t))) << t;
    EXPECT_TRUE(finite_pose(s.sample(t))) << t;
  }
}

TEST(Clip, WorldMatrixIsScaleThenRotateThenTranslate) {
  test::Rng rng(8);
  for (int n = 0; n < 1000; ++n) {
    const glm::vec3 s(rng.uniform(0.1f, 3), rng.uniform(0.1f, 3), rng.uniform(0.1f, 3));
    const Quat q = rng.unit_quat();
    const glm::vec3 t = rng.vec();
    // Independent construction with GLM: T · R · S.
    const glm::mat4 expected =
        glm::translate(glm::mat4(1), t) * glm::mat4_cast(math::to_glm(q)) * glm::scale(glm::mat4(1), s);
    const glm::mat4 m = math::affine_transformation(s, q, t);
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) EXPECT_NEAR(m[c][r], expected[c][r], 1e-5f);
    const glm::vec3 v = rng.vec();
    const glm::vec3 by_hand = math::rotate(q, v * s) + t;
    EXPECT_TRUE(VecNear(glm::vec3(m * glm::vec4(v, 1)), by_hand, 1e-4f));
  }
}

}  // namespace
}  // namespace qs::anim
