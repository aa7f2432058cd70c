// Cubic keyframes: Catmull-Rom translation and scale, SQUAD rotation. Through every key exactly, C¹ at
// interior keys (one-sided finite differences of order 2 from either side, in double), slerp on a great
// circle with equal spacing, the closed-form tangents, and linear/step segments untouched.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "anim/compare.h"
#include "support/random_quat.h"

namespace qs::anim {
namespace {

using test::QuatNear;
using test::VecNear;

// Random keys at uneven times (segments 0.5–2 s); every segment `mode`.
std::vector<Keyframe> random_keys(int n, unsigned seed, Interpolation mode = Interpolation::Cubic) {
  test::Rng rng(seed);
  std::vector<Keyframe> keys;
  float t = 0.25f;
  for (int i = 0; i < n; ++i) {
    keys.push_back({t, rng.vec(), glm::vec3(rng.uniform(0.2f, 2), rng.uniform(0.2f, 2), rng.uniform(0.2f, 2)),
                    rng.unit_quat(), mode});
    t += rng.uniform(0.5f, 2.0f);
  }
  return keys;
}

glm::dvec3 dvec(glm::vec3 v) {
  return glm::dvec3(v);
}

// The rotation vector (angle·axis) of q·r* in double, the w ≥ 0 representative: the log map at r.
glm::dvec3 rotation_vector(math::Quat q, math::Quat r) {
  const math::Quat d = math::multiply(q, math::conjugate(r));
  glm::dvec3 v(d.x, d.y, d.z);
  double w = d.w;
  if (w < 0) {
    v = -v;
    w = -w;
  }
  const double s = glm::length(v);
  return s == 0 ? glm::dvec3(0) : v * (2 * std::atan2(s, w) / s);
}

// Left and right derivatives at t by one-sided four-point differences,
// (11f(t) − 18f(t − δ) + 9f(t − 2δ) − 2f(t − 3δ))/6δ and its mirror: exact for cubics (so for the
// Hermite segments up to rounding), error O(δ³) otherwise. `f(s)` must be 0 at s = t (a difference to t).
template <typename F>
std::pair<glm::dvec3, glm::dvec3> one_sided(double t, double delta, const F& f) {
  const auto side = [&](double h) {
    return (18.0 * f(t + h) - 9.0 * f(t + 2 * h) + 2.0 * f(t + 3 * h)) / (6 * h);
  };
  return {side(-delta), side(delta)};
}

double relative(glm::dvec3 a, glm::dvec3 b) {
  return glm::length(a - b) / std::max(glm::length(a), glm::length(b));
}

struct Kinks {
  double translation = 0, scale = 0, rotation = 0;  // the largest relative left/right difference
};

// The largest relative difference between the left and right derivatives at the interior keys.
Kinks kinks(const Clip& c) {
  // Powers of two, so that t ± kδ are exact floats here; 3δ stays inside the shortest segment (0.5 s).
  // The Hermite segments are cubics, which the differences take exactly: a long step keeps rounding
  // (about 4e-7/δ) small; SQUAD is not, so a shorter one keeps the O(δ³) error small.
  constexpr double delta = 1.0 / 8, rotation_delta = 1.0 / 128;
  Kinks k;
  const auto times = c.times();
  for (std::size_t i = 1; i + 1 < times.size(); ++i) {
    const double t = times[i];
    const Pose at = c.sample(float(t));
    const auto tr = one_sided(
        t, delta, [&](double s) { return dvec(c.sample(float(s)).translation) - dvec(at.translation); });
    const auto sc =
        one_sided(t, delta, [&](double s) { return dvec(c.sample(float(s)).scale) - dvec(at.scale); });
    const auto ro = one_sided(t, rotation_delta, [&](double s) {
      return rotation_vector(c.sample(float(s)).rotation, at.rotation);
    });
    k.translation = std::max(k.translation, relative(tr.first, tr.second));
    k.scale = std::max(k.scale, relative(sc.first, sc.second));
    k.rotation = std::max(k.rotation, relative(ro.first, ro.second));
  }
  return k;
}

TEST(Cubic, PassesThroughEveryKeyExactly) {
  const std::vector<Keyframe> keys = random_keys(12, 1);
  const Clip c = Clip::build(keys);
  Sampler s(c);
  for (const Keyframe& k : keys) {
    for (const Pose& p : {c.sample(k.time), s.sample(k.time)}) {
      EXPECT_EQ(p.translation, k.translation);
      EXPECT_EQ(p.scale, k.scale);
      EXPECT_TRUE(math::equal(p.rotation, k.rotation));
    }
    // Just below and just above: within float rounding of the key (same rotation: ±q).
    for (float t : {std::nextafter(k.time, -INFINITY), std::nextafter(k.time, INFINITY)}) {
      const Pose p = c.sample(t);
      EXPECT_TRUE(VecNear(p.translation, k.translation, 1e-5f));
      EXPECT_TRUE(VecNear(p.scale, k.scale, 1e-5f));
      EXPECT_NEAR(std::fabs(math::dot(p.rotation, k.rotation)), 1.0f, 1e-6f);
    }
  }
}

TEST(Cubic, IsC1AtInteriorKeys) {
  for (unsigned seed : {2u, 3u, 4u}) {
    const Kinks k = kinks(Clip::build(random_keys(10, seed)));
    EXPECT_LT(k.translation, 1e-3) << seed;
    EXPECT_LT(k.scale, 1e-3) << seed;
    EXPECT_LT(k.rotation, 1e-3) << seed;
    std::printf(
        "cubic seed %u: worst relative left/right difference: translation %.2g, scale %.2g, rotation %.2g\n",
        seed, k.translation, k.scale, k.rotation);
  }
  // The same measurement sees the kinks of linear keys: it can tell.
  const Kinks linear = kinks(Clip::build(random_keys(10, 2, Interpolation::Linear)));
  EXPECT_GT(linear.translation, 0.1);
  EXPECT_GT(linear.rotation, 0.1);
}

// Equal spacing: the controls are Shoemake's textbook ones, and SQUAD is C¹ with them too.
TEST(Cubic, EqualSpacingIsC1WithTheTextbookControls) {
  std::vector<Keyframe> keys = random_keys(8, 5);
  for (std::size_t i = 0; i < keys.size(); ++i) keys[i].time = 1.5f * float(i);
  const Kinks k = kinks(Clip::build(keys));
  EXPECT_LT(k.rotation, 1e-3);
  EXPECT_LT(k.translation, 1e-3);
}

// Keys on one great circle, equally spaced in angle and time: SQUAD is slerp (its controls are the keys).
TEST(Cubic, ReducesToSlerpOnAGreatCircleWithEqualSpacing) {
  std::vector<Keyframe> keys;
  for (int i = 0; i < 6; ++i)
    keys.push_back({2.0f * float(i), glm::vec3(float(i)), glm::vec3(1.0f),
                    math::from_axis_angle({2, -1, 1}, 0.7f * float(i)), Interpolation::Cubic});
  const Clip c = Clip::build(keys);
  for (float t = 0.0f; t <= 10.0f; t += 0.01f) {
    const std::size_t i = std::min<std::size_t>(std::size_t(t / 2.0f), 4);
    const float u = (t - keys[i].time) / 2.0f;
    EXPECT_TRUE(QuatNear(c.sample(t).rotation, math::slerp(keys[i].rotation, keys[i + 1].rotation, u), 2e-6f))
        << "t = " << t;
    // Translation on a line at constant speed: Catmull-Rom's tangents are the slope, the curve the line.
    EXPECT_TRUE(VecNear(c.sample(t).translation, glm::vec3(t / 2.0f), 2e-6f)) << "t = " << t;
  }
}

// The Catmull-Rom tangents in closed form: (p_i+1 − p_i−1)/(t_i+1 − t_i−1), one-sided at the ends; the
// Hermite curve at u = 1/2 is (p0 + p1)/2 + d·(m0 − m1)/8.
TEST(Cubic, CatmullRomTangentsAndMidpoint) {
  const std::vector<Keyframe> keys = {
      {0.0f, {0, 0, 0}, glm::vec3(1), {}, Interpolation::Cubic},
      {1.0f, {1, 2, 0}, glm::vec3(2), {}, Interpolation::Cubic},
      {4.0f, {5, 2, -3}, glm::vec3(1), {}, Interpolation::Cubic},
  };
  const Clip c = Clip::build(keys);
  const Vec3Track& tr = c.tracks().translation;
  ASSERT_EQ(tr.interpolation[0], Interpolation::CubicSpline);
  EXPECT_TRUE(VecNear(tr.out_tangents[0], {1, 2, 0}, 1e-6f));                // (p1 − p0)/1
  EXPECT_TRUE(VecNear(tr.in_tangents[1], {5.0f / 4, 0.5f, -0.75f}, 1e-6f));  // (p2 − p0)/4
  EXPECT_TRUE(VecNear(tr.out_tangents[1], {5.0f / 4, 0.5f, -0.75f}, 1e-6f));
  EXPECT_TRUE(VecNear(tr.in_tangents[2], {4.0f / 3, 0, -1}, 1e-6f));  // (p2 − p1)/3
  const glm::vec3 m0(1, 2, 0), m1(1.25f, 0.5f, -0.75f), m2(4.0f / 3, 0, -1);
  EXPECT_TRUE(VecNear(c.sample(0.5f).translation, glm::vec3(0.5f, 1, 0) + (m0 - m1) / 8.0f, 1e-6f));
  EXPECT_TRUE(VecNear(c.sample(2.5f).translation, glm::vec3(3, 2, -1.5f) + 3.0f * (m1 - m2) / 8.0f, 1e-6f));
  // The rotation track stays Cubic: SQUAD.
  EXPECT_EQ(c.tracks().rotation.interpolation[0], Interpolation::Cubic);
  ASSERT_EQ(c.keys().size(), 3u);
  EXPECT_EQ(c.keys()[1].interpolation, Interpolation::Cubic);
}

// The sampler's SQUAD (precomputed data, fast sin/cos) is math::squad with math::squad_control's controls.
TEST(Cubic, SamplerIsMathSquad) {
  const std::vector<Keyframe> keys = random_keys(10, 6);
  const Clip c = Clip::build(keys);
  std::vector<math::Quat> s;
  for (std::size_t i = 0; i < keys.size(); ++i)
    s.push_back(i == 0 || i + 1 == keys.size()
                    ? keys[i].rotation
                    : math::squad_control(keys[i - 1].rotation, keys[i].rotation, keys[i + 1].rotation,
                                          keys[i].time - keys[i - 1].time, keys[i + 1].time - keys[i].time));
  Sampler sampler(c);
  for (float t = keys.front().time; t < keys.back().time; t += 0.007f) {
    std::size_t i = 0;
    while (keys[i + 1].time <= t) ++i;
    const float u = (t - keys[i].time) / (keys[i + 1].time - keys[i].time);
    const float sign = math::dot(keys[i].rotation, keys[i + 1].rotation) < 0 ? -1.0f : 1.0f;
    const math::Quat expected = math::squad(keys[i].rotation, math::scale(keys[i + 1].rotation, sign), s[i],
                                            math::scale(s[i + 1], sign), u);
    EXPECT_TRUE(QuatNear(c.sample(t).rotation, expected, 3e-6f)) << "t = " << t;
    EXPECT_TRUE(math::equal(sampler.sample(t).rotation, c.sample(t).rotation));
  }
}

// The lab's squad method (in double) draws the product's cubic rotation.
TEST(Cubic, CompareSquadIsTheProductsCubic) {
  const Clip c = Clip::build(random_keys(8, 7));
  for (float t = c.start_time(); t <= c.end_time(); t += 0.013f) {
    const glm::mat3 product = math::to_matrix(c.sample(t).rotation), lab = rotation_with(c, Method::Squad, t);
    for (int j = 0; j < 3; ++j) EXPECT_TRUE(VecNear(product[j], lab[j], 3e-6f)) << "t = " << t;
  }
}

// Linear and step segments of a clip with some cubic keys are sampled bit for bit as without them.
TEST(Cubic, LinearAndStepSegmentsUnchanged) {
  std::vector<Keyframe> plain = random_keys(12, 8, Interpolation::Linear);
  for (std::size_t i = 0; i < plain.size(); i += 3) plain[i].interpolation = Interpolation::Step;
  std::vector<Keyframe> mixed = plain;
  for (std::size_t i = 1; i < mixed.size(); i += 3) mixed[i].interpolation = Interpolation::Cubic;
  const Clip a = Clip::build(plain), b = Clip::build(mixed);
  for (float t = -1.0f; t < a.end_time() + 1; t += 0.003f) {
    std::size_t i = 0;
    while (i + 1 < mixed.size() && mixed[i + 1].time <= t) ++i;
    if (mixed[i].interpolation == Interpolation::Cubic && i + 1 < mixed.size() && t > mixed[i].time) continue;
    const Pose p = a.sample(t), q = b.sample(t);
    EXPECT_EQ(p.translation, q.translation) << t;
    EXPECT_EQ(p.scale, q.scale) << t;
    EXPECT_TRUE(math::equal(p.rotation, q.rotation)) << t;
  }
}

TEST(Cubic, TracksRoundTripThroughFromTracks) {
  const Clip c = Clip::build(random_keys(9, 9));
  const Clip d = Clip::from_tracks(c.tracks());
  for (float t = -0.5f; t < c.end_time() + 0.5f; t += 0.011f) {
    const Pose p = c.sample(t), q = d.sample(t);
    EXPECT_EQ(p.translation, q.translation);
    EXPECT_EQ(p.scale, q.scale);
    EXPECT_TRUE(math::equal(p.rotation, q.rotation));
  }
  // Cubic given in tracks directly, each track with its own times.
  Tracks t;
  t.translation = {{0, 1, 3},
                   {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}},
                   {Interpolation::Cubic, Interpolation::Cubic, Interpolation::Cubic},
                   {},
                   {}};
  t.rotation = {{0, 2, 2.5f, 4},
                {math::identity(), math::from_axis_angle({0, 1, 0}, 1), math::from_axis_angle({1, 0, 0}, 1),
                 math::identity()},
                {Interpolation::Cubic, Interpolation::Linear, Interpolation::Cubic, Interpolation::Cubic},
                {},
                {}};
  const Clip e = Clip::from_tracks(t);
  EXPECT_EQ(e.tracks().translation.interpolation[0], Interpolation::CubicSpline);
  EXPECT_TRUE(VecNear(e.tracks().translation.in_tangents[1], {1.0f / 3, 1.0f / 3, 0}, 1e-6f));
  EXPECT_TRUE(math::equal(e.sample(2.5f).rotation, t.rotation.values[2]));
  EXPECT_TRUE(e.keys().empty());
}

TEST(Cubic, TangentsBeyondTheRangeAreRefused) {
  std::vector<Keyframe> keys = {{0.0f, {-8e37f, 0, 0}, glm::vec3(1), {}, Interpolation::Cubic},
                                {1.0f, {8e37f, 0, 0}, glm::vec3(1), {}, Interpolation::Cubic},
                                {2.0f, {0, 0, 0}, glm::vec3(1), {}, Interpolation::Cubic}};
  try {
    Clip::build(keys);
    FAIL() << "accepted";
  } catch (const ClipError& e) {
    EXPECT_STREQ(e.what(),
                 "keyframes[0].interpolation: 'cubic': the translation tangent from the neighbouring keys "
                 "(change per second) is too large to interpolate: each component times the segment length "
                 "(1 s) must be within ±8.5070587e+37");
  }
  // The same keys as linear are fine, and so is cubic with room to spare.
  for (Keyframe& k : keys) k.interpolation = Interpolation::Linear;
  EXPECT_NO_THROW(Clip::build(keys));
  keys[0].translation.x = -4e37f;
  keys[1].translation.x = 4e37f;
  for (Keyframe& k : keys) k.interpolation = Interpolation::Cubic;
  EXPECT_NO_THROW(Clip::build(keys));
  // glTF's CubicSpline still needs tangents, which keyframes do not have.
  keys[0].interpolation = Interpolation::CubicSpline;
  EXPECT_THROW(Clip::build(keys), ClipError);
}

// Every sample of a cubic clip is finite, however extreme its (valid) keys.
TEST(Cubic, ExtremeKeysStayFinite) {
  test::Rng rng(10);
  for (int n = 0; n < 50; ++n) {
    std::vector<Keyframe> keys;
    float t = 0;
    for (int i = 0; i < 6; ++i) {
      const float big = 4e37f;
      keys.push_back({t,
                      {rng.uniform(-1, 1) * big, 0, rng.uniform(-1, 1) * big},
                      glm::vec3(rng.uniform(0.1f, 1) * big),
                      rng.unit_quat(),
                      Interpolation::Cubic});
      t += rng.uniform(1.0f, 3.0f);
    }
    const Clip c = Clip::build(keys);
    for (float s = -1; s < t + 1; s += 0.05f) {
      const glm::mat4 m = world_matrix(c.sample(s));
      for (int j = 0; j < 4; ++j)
        for (int r = 0; r < 4; ++r) ASSERT_TRUE(std::isfinite(m[j][r])) << s;
    }
  }
}

}  // namespace
}  // namespace qs::anim
