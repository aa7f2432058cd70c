// Clips built from independent tracks: own times and interpolation per track, glTF's cubic spline
// (checked against polynomials it must reproduce and the spec formula in double), the keyframe view,
// the Sampler's cursor per track, and the refusals of Clip::from_tracks.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "anim/clip.h"
#include "support/errors.h"
#include "support/random_quat.h"

namespace qs::anim {
namespace {

using math::Quat;
using test::QuatNear;
using test::VecNear;
constexpr Interpolation kLin = Interpolation::Linear, kStep = Interpolation::Step,
                        kCubic = Interpolation::CubicSpline;

bool same(const Pose& a, const Pose& b) {
  return a.translation == b.translation && a.scale == b.scale && math::equal(a.rotation, b.rotation);
}

Vec3Track vec3_track(std::vector<float> times, std::vector<glm::vec3> values, Interpolation mode) {
  Vec3Track t;
  t.interpolation.assign(times.size(), mode);
  t.times = std::move(times);
  t.values = std::move(values);
  return t;
}

QuatTrack quat_track(std::vector<float> times, std::vector<Quat> values, Interpolation mode) {
  QuatTrack t;
  t.interpolation.assign(times.size(), mode);
  t.times = std::move(times);
  t.values = std::move(values);
  return t;
}

std::string from_tracks_error(Tracks t) {
  return test::error_of<ClipError>([&] { Clip::from_tracks(std::move(t)); });
}

TEST(Tracks, SharedTimesGiveTheKeyframeClipBitForBit) {
  const Clip keys = default_clip();
  Tracks t;
  for (const Keyframe& k : keys.keys()) {
    t.translation.times.push_back(k.time);
    t.rotation.times.push_back(k.time);
    t.scale.times.push_back(k.time);
    t.translation.values.push_back(k.translation);
    t.rotation.values.push_back(k.rotation);
    t.scale.values.push_back(k.scale);
  }
  t.translation.interpolation.assign(5, kLin);
  t.rotation.interpolation.assign(5, kLin);
  t.scale.interpolation.assign(5, kLin);
  const Clip tracks = Clip::from_tracks(t);
  ASSERT_EQ(tracks.keys().size(), 5u);  // the keyframe view is rebuilt
  for (std::size_t i = 0; i < 5; ++i) EXPECT_EQ(tracks.keys()[i].translation, keys.keys()[i].translation);
  Sampler a(keys), b(tracks);
  for (float s = -1.0f; s < 9.0f; s += 0.01f) {
    EXPECT_TRUE(same(keys.sample(s), tracks.sample(s))) << s;
    EXPECT_TRUE(same(a.sample(s), b.sample(s))) << s;
  }
}

TEST(Tracks, EachTrackHasItsOwnTimesAndInterpolation) {
  Tracks t;
  t.translation = vec3_track({0, 10}, {{0, 0, 0}, {10, 20, 30}}, kLin);
  const Quat q0 = math::identity(), q1 = math::from_axis_angle({0, 0, 1}, 1.0f),
             q2 = math::from_axis_angle({0, 1, 0}, 2.0f);
  t.rotation = quat_track({1, 2, 4}, {q0, q1, q2}, kLin);
  t.scale = vec3_track({0, 5}, {glm::vec3(1), glm::vec3(3)}, kStep);
  const Clip c = Clip::from_tracks(t, false);
  EXPECT_TRUE(c.keys().empty());  // times differ: no keyframe view
  EXPECT_EQ(c.start_time(), 0.0f);
  EXPECT_EQ(c.end_time(), 10.0f);
  EXPECT_EQ(std::vector<float>(c.times().begin(), c.times().end()), (std::vector<float>{0, 1, 2, 4, 5, 10}));
  EXPECT_EQ(c.size(), 6u);
  EXPECT_FALSE(c.loop());

  const Pose p = c.sample(3.0f);
  EXPECT_TRUE(VecNear(p.translation, {3, 6, 9}, 1e-6f));
  EXPECT_TRUE(QuatNear(p.rotation, math::slerp(q1, q2, 0.5f), 1e-6f));
  EXPECT_EQ(p.scale, glm::vec3(1));  // step: key 0 held until t = 5
  EXPECT_EQ(c.sample(5.0f).scale, glm::vec3(3));
  EXPECT_TRUE(math::equal(c.sample(0.5f).rotation, q0));  // before the rotation track's first key
  EXPECT_TRUE(math::equal(c.sample(7.0f).rotation, q2));  // after its last
}

TEST(Tracks, EmptyTracksStayAtTheIdentity) {
  Tracks t;
  t.rotation = quat_track({2, 3}, {math::identity(), math::from_axis_angle({1, 0, 0}, 1)}, kLin);
  const Clip c = Clip::from_tracks(t);
  EXPECT_EQ(c.start_time(), 2.0f);
  EXPECT_EQ(c.end_time(), 3.0f);
  const Pose p = c.sample(2.5f);
  EXPECT_EQ(p.translation, glm::vec3(0));
  EXPECT_EQ(p.scale, glm::vec3(1));
  EXPECT_NEAR(math::to_axis_angle(p.rotation).radians, 0.5f, 1e-6f);
  EXPECT_TRUE(Clip::from_tracks({}).empty());
}

// A cubic Hermite with tangents equal to a cubic polynomial's derivative reproduces it exactly, but
// only if the tangents (given per second) are scaled by the segment length, as glTF specifies.
TEST(Tracks, CubicSplineReproducesACubicPolynomial) {
  const auto f = [](double t) { return t * t * t - 2 * t; };
  const auto df = [](double t) { return 3 * t * t - 2; };
  Vec3Track tr = vec3_track({1, 3, 3.5f}, {}, kCubic);
  for (float t : tr.times) {
    tr.values.push_back(glm::vec3(float(f(t)), 1, 2));
    tr.in_tangents.push_back(glm::vec3(float(df(t)), 0, 0));
    tr.out_tangents.push_back(glm::vec3(float(df(t)), 0, 0));
  }
  Tracks t;
  t.translation = tr;
  const Clip c = Clip::from_tracks(t);
  Sampler s(c);
  for (double x = 1; x <= 3.5; x += 0.01) {
    const glm::vec3 p = s.sample(float(x)).translation;
    EXPECT_NEAR(p.x, f(float(x)), 2e-5 * (1 + std::fabs(f(x)))) << x;
    EXPECT_EQ(p.y, 1.0f);
  }
  EXPECT_EQ(c.sample(3.0f).translation, tr.values[1]);  // exact at keys
}

// The spec's formula written out in double for a rotation track with arbitrary tangents: normalized
// after evaluation, no shortest-path flip.
TEST(Tracks, CubicRotationFollowsTheSpecFormulaAndIsNormalized) {
  test::Rng rng(21);
  QuatTrack tr;
  for (int i = 0; i < 6; ++i) {
    tr.times.push_back(0.7f * float(i) + (i ? rng.uniform(0, 0.3f) : 0));
    tr.values.push_back(rng.unit_quat());
    tr.in_tangents.push_back(
        {rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-2, 2)});
    tr.out_tangents.push_back(
        {rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-2, 2)});
  }
  tr.interpolation.assign(6, kCubic);
  Tracks t;
  t.rotation = tr;
  const Clip c = Clip::from_tracks(t);
  for (int n = 0; n < 2000; ++n) {
    const float x = rng.uniform(tr.times.front(), tr.times.back());
    std::size_t k = 0;
    while (k + 2 < tr.times.size() && x >= tr.times[k + 1]) ++k;
    const double td = double(tr.times[k + 1]) - tr.times[k], u = (x - tr.times[k]) / td;
    const double h00 = 2 * u * u * u - 3 * u * u + 1, h10 = u * u * u - 2 * u * u + u,
                 h01 = -2 * u * u * u + 3 * u * u, h11 = u * u * u - u * u;
    const auto comp = [&](float Quat::*m) {
      return h00 * (tr.values[k].*m) + h10 * td * (tr.out_tangents[k].*m) + h01 * (tr.values[k + 1].*m) +
             h11 * td * (tr.in_tangents[k + 1].*m);
    };
    const double e[4] = {comp(&Quat::x), comp(&Quat::y), comp(&Quat::z), comp(&Quat::w)};
    const double len = std::sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2] + e[3] * e[3]);
    const Quat expected{float(e[0] / len), float(e[1] / len), float(e[2] / len), float(e[3] / len)};
    const Quat got = c.sample(x).rotation;
    EXPECT_TRUE(QuatNear(got, expected, 2e-5f)) << x;
    EXPECT_NEAR(math::norm(got), 1.0f, 1e-6f);
  }
}

TEST(Tracks, CubicRotationThroughZeroStaysFinite) {
  // q(u) passes through the zero quaternion at u = 0.5: values ±q with zero tangents.
  QuatTrack tr = quat_track({0, 1}, {math::identity(), {0, 0, 0, -1}}, kCubic);
  tr.in_tangents.assign(2, Quat{0, 0, 0, 0});
  tr.out_tangents.assign(2, Quat{0, 0, 0, 0});
  Tracks t;
  t.rotation = tr;
  const Clip c = Clip::from_tracks(t);
  for (float u : {0.25f, 0.5f, 0.75f}) {
    const Quat q = c.sample(u).rotation;
    EXPECT_NEAR(math::norm(q), 1.0f, 1e-6f) << u;
  }
}

TEST(Tracks, MixedInterpolationWithinATrack) {
  Vec3Track tr = vec3_track({0, 1, 2, 3}, {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}}, kLin);
  tr.interpolation = {kStep, kCubic, kLin, kLin};
  tr.in_tangents.assign(4, glm::vec3(1, 0, 0));
  tr.out_tangents.assign(4, glm::vec3(1, 0, 0));
  Tracks t;
  t.scale = vec3_track({0}, {glm::vec3(2)}, kLin);
  t.translation = tr;
  const Clip c = Clip::from_tracks(t);
  EXPECT_EQ(c.sample(0.9f).translation.x, 0.0f);             // step
  EXPECT_NEAR(c.sample(1.25f).translation.x, 1.25f, 1e-6f);  // cubic with slope-1 tangents: a line
  EXPECT_NEAR(c.sample(2.5f).translation.x, 2.5f, 1e-6f);    // linear
  EXPECT_EQ(c.sample(2.5f).scale, glm::vec3(2));             // a one-key track is constant
}

TEST(Tracks, SamplerKeepsACursorPerTrack) {
  test::Rng rng(5);
  Tracks t;
  const auto times = [&](int n, float step) {
    std::vector<float> ts;
    for (int i = 0; i < n; ++i) ts.push_back(step * float(i));
    return ts;
  };
  t.translation = vec3_track(times(40, 0.25f), {}, kLin);
  t.rotation = quat_track(times(400, 0.025f), {}, kLin);
  t.scale = vec3_track(times(7, 10.0f / 6), {}, kStep);
  for (std::size_t i = 0; i < 40; ++i) t.translation.values.push_back(rng.vec());
  for (std::size_t i = 0; i < 400; ++i) t.rotation.values.push_back(rng.unit_quat());
  for (std::size_t i = 0; i < 7; ++i) t.scale.values.push_back(glm::vec3(rng.uniform(0.5f, 2)));
  const Clip c = Clip::from_tracks(t);
  Sampler s(c);
  std::size_t last[3] = {0, 0, 0};
  for (double x = 0; x < c.end_time(); x += 0.001) {
    EXPECT_TRUE(same(s.sample(float(x)), c.sample(float(x)))) << x;
    for (Path p : {Path::Translation, Path::Rotation, Path::Scale}) {
      const std::size_t k = static_cast<std::size_t>(p);
      EXPECT_LE(s.cursor(p) - last[k], 1u) << path_name(p);
      last[k] = s.cursor(p);
    }
  }
  EXPECT_EQ(last[0], 38u);
  EXPECT_EQ(last[1], 398u);
  EXPECT_EQ(last[2], 5u);
  for (int n = 0; n < 5000; ++n) {  // random seeks
    const float x = rng.uniform(-1, 12);
    EXPECT_TRUE(same(s.sample(x), c.sample(x))) << x;
  }
}

TEST(Tracks, RefusalsNameTheTrack) {
  Tracks t;
  t.translation = vec3_track({0, 1}, {{0, 0, 0}}, kLin);
  EXPECT_EQ(from_tracks_error(t), "translation.values: has 1 entries, expected 2 (one per key time)");
  t.translation = vec3_track({0, 1}, {{0, 0, 0}, {1, 1, 1}}, kCubic);
  EXPECT_EQ(from_tracks_error(t), "translation.in_tangents: has 0 entries, expected 2 (one per key time)");
  t.translation = {};
  t.rotation = quat_track({0, 2, 2}, {math::identity(), math::identity(), math::identity()}, kLin);
  EXPECT_EQ(from_tracks_error(t), "rotation.times[2]: must be greater than rotation.times[1] (2 <= 2)");
  t.rotation = quat_track({0}, {{0, 0, 0, 0}}, kLin);
  EXPECT_EQ(from_tracks_error(t), "rotation.values[0]: must be a non-zero finite quaternion");
  t.rotation = {};
  t.scale = vec3_track({0}, {glm::vec3(0)}, kLin);
  EXPECT_EQ(from_tracks_error(t), "scale.values[0]: every component must be finite and greater than 0");
  t.scale = vec3_track({0, 1e30f}, {glm::vec3(1), glm::vec3(1)}, kCubic);
  t.scale.in_tangents.assign(2, glm::vec3(0));
  t.scale.out_tangents.assign(2, glm::vec3(1e10f));
  EXPECT_EQ(from_tracks_error(t),
            "scale.out_tangents[0]: must be finite, and each component times the segment length (1e+30 s) "
            "small enough to interpolate");
  t.scale.out_tangents.assign(2, glm::vec3(std::numeric_limits<float>::quiet_NaN()));
  t.scale.times = {0, 1};
  EXPECT_NE(from_tracks_error(t), "(no error)");
  // Keyframes cannot be cubic: they have no tangents.
  Keyframe k;
  k.interpolation = kCubic;
  EXPECT_THROW(Clip::build({k}), ClipError);
}

// The largest tangents build() accepts still sample to finite poses everywhere.
TEST(Tracks, ExtremeAcceptedTangentsSampleFinite) {
  const float m = kMaxMagnitude;
  Vec3Track tr = vec3_track({0, 1, 3}, {{m, -m, m}, {-m, m, -m}, {m, m, m}}, kCubic);
  tr.out_tangents = {{m, m, -m}, {m / 2, -m / 2, m / 2}, {m, m, m}};
  tr.in_tangents = {{-m, -m, m}, {-m, m, -m}, {-m / 2, m / 2, m / 2}};
  QuatTrack ro = quat_track({0, 2}, {math::identity(), {0, 1, 0, 0}}, kCubic);
  ro.out_tangents = {{5e14f, -5e14f, 5e14f, 5e14f}, {0, 0, 0, 0}};
  ro.in_tangents = {{0, 0, 0, 0}, {-5e14f, 5e14f, 5e14f, -5e14f}};
  Tracks t;
  t.translation = tr;
  t.rotation = ro;
  const Clip c = Clip::from_tracks(t);
  for (float x = -0.5f; x < 3.5f; x += 0.001f) {
    const glm::mat4 w = world_matrix(c.sample(x));
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) ASSERT_TRUE(std::isfinite(w[i][j])) << x;
  }
}

// affine_transformation writes out math::to_matrix's entries: same floats as composing the two.
TEST(Tracks, WorldMatrixIsBitIdenticalToTheRotationMatrixTimesScale) {
  test::Rng rng(9);
  for (int n = 0; n < 10000; ++n) {
    const Quat q = rng.unit_quat();
    const glm::vec3 s(rng.uniform(0.1f, 3), rng.uniform(0.1f, 3), rng.uniform(0.1f, 3)), t = rng.vec();
    const glm::mat3 r = math::to_matrix(q);
    const glm::mat4 m = math::affine_transformation(s, q, t);
    for (int c = 0; c < 3; ++c) {
      ASSERT_EQ(glm::vec3(m[c]), r[c] * s[c]) << n;
      ASSERT_EQ(m[c][3], 0.0f);
    }
    ASSERT_EQ(m[3], glm::vec4(t, 1.0f));
  }
}

}  // namespace
}  // namespace qs::anim
