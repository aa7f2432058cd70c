// The interpolation lab's methods against closed forms: slerp's constant speed θ/Δt, lerp's |q|² shrink,
// nlerp's speed 2ψ'(u)/Δt, matrix lerp's column lengths, Euler's path; keys exact for every method.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "anim/compare.h"
#include "support/random_quat.h"

namespace qs::anim {
namespace {

constexpr float kPi = std::numbers::pi_v<float>;

math::Quat about(glm::vec3 axis, float degrees) {
  return math::from_axis_angle(axis, degrees * kPi / 180.0f);
}

// Two keys: the identity at t = 1, `q1` at t = 1 + d.
Clip segment(math::Quat q1, float d = 2.0f, Interpolation mode = Interpolation::Linear) {
  return Clip::build({{1.0f, glm::vec3(0.0f), glm::vec3(1.0f), math::identity(), mode},
                      {1.0f + d, glm::vec3(0.0f), glm::vec3(1.0f), q1, mode}});
}

Clip random_clip(int n, unsigned seed, bool with_steps = true) {
  test::Rng rng(seed);
  std::vector<Keyframe> keys;
  float t = 0.5f;
  for (int i = 0; i < n; ++i) {
    keys.push_back({t, rng.vec(), glm::vec3(rng.uniform(0.2f, 2)), rng.unit_quat(),
                    with_steps && i % 4 == 2 ? Interpolation::Step : Interpolation::Linear});
    t += rng.uniform(0.05f, 1.5f);
  }
  return Clip::build(std::move(keys));
}

float max_abs_diff(const glm::mat4& a, const glm::mat4& b) {
  float d = 0;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) d = std::max(d, std::fabs(a[c][r] - b[c][r]));
  return d;
}
float max_abs_diff(const glm::mat3& a, const glm::mat3& b) {
  return max_abs_diff(glm::mat4(a), glm::mat4(b));
}

bool finite(glm::vec3 v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// The rotation angle between two rotation matrices (column vectors).
double angle(const glm::mat3& a, const glm::mat3& b) {
  const glm::dmat3 r = glm::dmat3(b) * glm::transpose(glm::dmat3(a));
  return std::acos(std::clamp((r[0][0] + r[1][1] + r[2][2] - 1.0) / 2.0, -1.0, 1.0));
}

TEST(Compare, NamesRoundTrip) {
  for (Method m : kAllMethods) EXPECT_EQ(parse_method(method_name(m)), m);
  EXPECT_STREQ(method_name(Method::Squad), "squad");
  EXPECT_EQ(parse_method("Slerp"), std::nullopt);
  EXPECT_EQ(parse_method(""), std::nullopt);
  EXPECT_EQ(parse_method("slerpx"), std::nullopt);
}

TEST(Compare, SlerpIsTheProductsWorldMatrix) {
  for (const Clip& c : {default_clip(), random_clip(40, 1)}) {
    for (float t = c.start_time() - 0.5f; t < c.end_time() + 0.5f; t += 0.0137f) {
      const glm::mat4 product = world_matrix(c.sample(t));
      const glm::mat4 lab = world_matrix_with(c, Method::Slerp, t);
      EXPECT_LT(max_abs_diff(product, lab), 2e-6f) << "t = " << t;
    }
  }
}

// lerp halfway between the identity and 120° about y: q = (e + q1)/2 with e·q1 = cos 60°, so
// ‖q‖² = (2 + 2 cos 60°)/4 = 3/4; q·v·q* scales by ‖q‖², the matrix's determinant is ‖q‖⁶ = 27/64.
TEST(Compare, LerpShrinksMidSegment) {
  const Clip c = segment(about({0, 1, 0}, 120));
  const glm::mat3 m = rotation_with(c, Method::Lerp, 2.0f);
  EXPECT_NEAR(glm::determinant(m), 27.0 / 64.0, 1e-6);
  for (int j = 0; j < 3; ++j) EXPECT_NEAR(glm::length(m[j]), 0.75, 1e-6);
  // Its nearest rotation is nlerp's (the same direction in quaternion space).
  EXPECT_LT(max_abs_diff(m / 0.75f, rotation_with(c, Method::Nlerp, 2.0f)), 1e-6f);
  // Every other method but matrix stays rigid.
  for (Method r : {Method::Slerp, Method::Nlerp, Method::Euler, Method::Squad})
    EXPECT_NEAR(glm::determinant(rotation_with(c, r, 2.0f)), 1.0, 1e-6) << method_name(r);
  // Less than 90° shrinks too, but less: 60° gives ‖q‖² = (1 + cos 30°)/2.
  const float s = 0.5f * (1.0f + std::cos(kPi / 6));
  EXPECT_NEAR(glm::determinant(rotation_with(segment(about({1, 0, 0}, 60)), Method::Lerp, 2.0f)), s * s * s,
              1e-6);
}

// Matrix lerp halfway to 120° about y: column x is ((1 + cos 120°)/2, 0, −sin 120°/2), of length
// √((1 + cos 120°)/2) = cos 60° = 1/2; column y (the axis) keeps length 1. Not orthonormal.
TEST(Compare, MatrixLerpIsNotOrthonormal) {
  const glm::mat3 m = rotation_with(segment(about({0, 1, 0}, 120)), Method::Matrix, 2.0f);
  EXPECT_NEAR(glm::length(m[0]), 0.5, 1e-6);
  EXPECT_NEAR(glm::length(m[1]), 1.0, 1e-6);
  EXPECT_NEAR(glm::length(m[2]), 0.5, 1e-6);
  EXPECT_NEAR(glm::determinant(m), 0.25, 1e-6);
  const glm::mat3 mtm = glm::transpose(m) * m;
  EXPECT_GT(max_abs_diff(mtm, glm::mat3(1.0f)), 0.7f);
}

// Slerp turns at θ/Δt: 120° in 2 s is (2π/3)/2 rad/s everywhere inside the segment.
TEST(Compare, SlerpSpeedIsFlat) {
  const Clip c = segment(about({1, 2, -1}, 120));
  const double expected = (2 * std::numbers::pi / 3) / 2;
  for (float t = 1.0f; t <= 3.0f; t += 0.01f)
    EXPECT_NEAR(angular_speed(c, Method::Slerp, t), expected, 1e-3 * expected) << "t = " << t;
  // Random segments: 2·acos|q0·q1| per segment length.
  const Clip r = random_clip(30, 2, false);
  const QuatTrack& tr = r.tracks().rotation;
  for (std::size_t i = 0; i + 1 < tr.size(); ++i) {
    const double theta =
        2 * std::acos(std::min(1.0, std::fabs(double(math::dot(tr.values[i], tr.values[i + 1])))));
    const double d = double(tr.times[i + 1]) - tr.times[i];
    for (double f : {0.0, 0.1, 0.5, 0.9}) {
      const float t = float(tr.times[i] + f * d);
      EXPECT_NEAR(angular_speed(r, Method::Slerp, t), theta / d, 1e-3 * theta / d + 1e-6) << i << " " << f;
    }
  }
}

// nlerp from e to q1 = (sin α·n, cos α) is ∝ (u sin α·n, 1 − u + u cos α): half-angle
// ψ(u) = atan2(u sin α, 1 − u + u cos α), ψ'(u) = sin α / ((1 − u + u cos α)² + u² sin² α), speed 2ψ'/Δt.
TEST(Compare, NlerpSpeedPeaksMidSegment) {
  const double alpha = std::numbers::pi / 3, d = 2;  // 120°
  const Clip c = segment(about({0, 0, 1}, 120), float(d));
  const auto expected = [&](double u) {
    const double a = 1 - u + u * std::cos(alpha), b = u * std::sin(alpha);
    return 2 * std::sin(alpha) / (a * a + b * b) / d;
  };
  for (double u : {0.1, 0.3, 0.5, 0.7, 0.9}) {
    const float t = float(1 + u * d);
    EXPECT_NEAR(angular_speed(c, Method::Nlerp, t), expected(u), 1e-4 * expected(u)) << "u = " << u;
  }
  EXPECT_GT(angular_speed(c, Method::Nlerp, 2.0f), 1.2 * angular_speed(c, Method::Nlerp, 1.2f));
  // Lerp's nearest rotation is nlerp's: the same speed.
  EXPECT_NEAR(angular_speed(c, Method::Lerp, 1.7f), angular_speed(c, Method::Nlerp, 1.7f), 1e-5);
}

// Euler: a turn about y alone is a yaw alone, which Euler lerps exactly like slerp; a generic turn
// leaves slerp's great circle.
TEST(Compare, EulerMatchesSlerpForYawOnlyAndDiffersOtherwise) {
  const Clip yaw = segment(about({0, 1, 0}, 100));
  for (float t = 1.0f; t <= 3.0f; t += 0.05f)
    EXPECT_LT(max_abs_diff(rotation_with(yaw, Method::Euler, t), rotation_with(yaw, Method::Slerp, t)),
              1e-6f);
  const Clip generic = segment(about({1, 1, 1}, 120));
  const double mid =
      angle(rotation_with(generic, Method::Euler, 2.0f), rotation_with(generic, Method::Slerp, 2.0f));
  EXPECT_GT(mid, 0.05) << "Euler's midpoint " << mid << " rad from slerp's";
  // Both still meet at the keys.
  for (float t : {1.0f, 3.0f})
    EXPECT_EQ(rotation_with(generic, Method::Euler, t), rotation_with(generic, Method::Slerp, t));
}

// Euler angles of each key reproduce the key: the decomposition is right, also at ±90° pitch.
TEST(Compare, EulerKeysRoundTripIncludingGimbalLock) {
  test::Rng rng(7);
  for (int n = 0; n < 200; ++n) {
    const math::Quat q1 = n < 2 ? about({1, 0, 0}, n == 0 ? 90.0f : -90.0f) : rng.unit_quat();
    const Clip c = segment(q1);
    // Just before the second key Euler is within float rounding of it.
    const glm::mat3 near_end = rotation_with(c, Method::Euler, std::nextafter(3.0f, 0.0f));
    EXPECT_LT(max_abs_diff(near_end, math::to_matrix(q1)), 1e-5f) << n;
  }
}

TEST(Compare, KeysExactForEveryMethodAndProbesAroundThem) {
  const Clip c = random_clip(12, 3);
  const QuatTrack& tr = c.tracks().rotation;
  for (Method m : kAllMethods) {
    for (std::size_t i = 0; i < tr.size(); ++i) {
      const float t = tr.times[i];
      const glm::mat3 key = math::to_matrix(tr.values[i]);
      EXPECT_EQ(rotation_with(c, m, t), key) << method_name(m) << " key " << i;
      // Just below: the end of segment i − 1, which a step segment holds at key i − 1.
      const bool held = i > 0 && tr.interpolation[i - 1] == Interpolation::Step;
      const glm::mat3 below = held ? math::to_matrix(tr.values[i - 1]) : key;
      EXPECT_LT(max_abs_diff(rotation_with(c, m, std::nextafter(t, -INFINITY)), below), 2e-5f)
          << method_name(m) << " just below key " << i;
      EXPECT_LT(max_abs_diff(rotation_with(c, m, std::nextafter(t, INFINITY)), key), 2e-5f)
          << method_name(m) << " just above key " << i;
      const glm::vec3 f = forward_axis(c, m, t);
      EXPECT_TRUE(test::VecNear(f, key[2], 1e-6f)) << method_name(m);
    }
    EXPECT_EQ(rotation_with(c, m, -100.0f), math::to_matrix(tr.values.front()));
    EXPECT_EQ(rotation_with(c, m, 1e30f), math::to_matrix(tr.values.back()));
    EXPECT_EQ(rotation_with(c, m, NAN), math::to_matrix(tr.values.front()));
  }
}

TEST(Compare, StepSegmentsStayStepAndHaveNoSpeed) {
  const Clip c = segment(about({0, 1, 0}, 90), 2.0f, Interpolation::Step);
  for (Method m : kAllMethods) {
    EXPECT_EQ(rotation_with(c, m, 2.0f), glm::mat3(1.0f)) << method_name(m);
    EXPECT_EQ(angular_speed(c, m, 2.0f), 0.0f) << method_name(m);
    EXPECT_EQ(angular_speed(c, m, 2.9999f), 0.0f) << method_name(m);
  }
}

TEST(Compare, AngularSpeedIsFiniteEverywhereAndZeroOutsideTheKeys) {
  const Clip c = random_clip(20, 4);
  test::Rng rng(5);
  for (Method m : kAllMethods) {
    for (int n = 0; n < 2000; ++n) {
      const float t = rng.uniform(c.start_time() - 1, c.end_time() + 1);
      EXPECT_TRUE(std::isfinite(angular_speed(c, m, t))) << method_name(m) << " t = " << t;
      EXPECT_TRUE(finite(forward_axis(c, m, t)));
    }
    for (float t : {-1e38f, c.start_time() - 0.01f, c.end_time() + 0.01f, 3e38f, float(NAN), float(INFINITY)})
      EXPECT_EQ(angular_speed(c, m, t), 0.0f) << method_name(m) << " t = " << t;
    EXPECT_EQ(angular_speed(Clip(), m, 1.0f), 0.0f);
    EXPECT_EQ(rotation_with(Clip(), m, 1.0f), glm::mat3(1.0f));
  }
}

// Matrix lerp halfway between keys 180° apart is singular: still a finite speed and axis.
TEST(Compare, HalfTurnSegmentsStayFinite) {
  const Clip c = segment(about({0, 0, 1}, 180));
  for (Method m : kAllMethods) {
    for (float t : {1.5f, 2.0f, 2.5f}) {
      EXPECT_TRUE(std::isfinite(angular_speed(c, m, t))) << method_name(m);
      EXPECT_TRUE(finite(forward_axis(c, m, t))) << method_name(m);
    }
  }
}

// The quaternion is the rotation of rotation_with: itself for the rigid methods, lerp's matrix divided by
// its scale ‖q‖², matrix lerp's polar factor (whose +Z image forward_axis gives); slerp's is the
// product's own quaternion, sign included.
TEST(Compare, QuaternionIsTheMethodsRotation) {
  const Clip c = random_clip(15, 6);
  test::Rng rng(8);
  for (int n = 0; n < 500; ++n) {
    const float t = rng.uniform(c.start_time() - 0.2f, c.end_time() + 0.2f);
    for (Method m : kAllMethods) {
      const math::Quat q = rotation_quat_with(c, m, t);
      EXPECT_NEAR(math::norm(q), 1.0f, 1e-6f);
      const glm::mat3 r = math::to_matrix(q), with = rotation_with(c, m, t);
      if (m == Method::Lerp) {
        EXPECT_LT(max_abs_diff(r * glm::length(with[0]), with), 2e-6f) << t;
      } else if (m == Method::Matrix) {
        EXPECT_TRUE(test::VecNear(r[2], forward_axis(c, m, t), 2e-6f)) << t;
        // The polar factor: with = r·P with P = rᵀ·with symmetric (and positive definite).
        const glm::mat3 p = glm::transpose(r) * with;
        EXPECT_LT(max_abs_diff(p, glm::transpose(p)), 2e-6f) << t;
        EXPECT_GT(glm::determinant(p), 0.0f);
      } else {
        EXPECT_LT(max_abs_diff(r, with), 2e-6f) << method_name(m) << " t = " << t;
      }
    }
    EXPECT_TRUE(test::QuatNear(rotation_quat_with(c, Method::Slerp, t), c.sample(t).rotation, 2e-6f)) << t;
  }
  for (const float t : c.times())
    for (Method m : kAllMethods) {
      const math::Quat q = rotation_quat_with(c, m, t), key = c.sample(t).rotation;
      EXPECT_TRUE(math::equal(q, key)) << method_name(m) << " t = " << t;
    }
}

// Squad through keys on one great circle, equally spaced in angle and time, is slerp.
TEST(Compare, SquadIsSlerpOnAGreatCircleWithEqualSpacing) {
  std::vector<Keyframe> keys;
  for (int i = 0; i < 5; ++i)
    keys.push_back({float(i), glm::vec3(0.0f), glm::vec3(1.0f), about({1, -2, 3}, 50.0f * i)});
  const Clip c = Clip::build(std::move(keys));
  for (float t = 0.0f; t <= 4.0f; t += 0.03f)
    EXPECT_LT(max_abs_diff(rotation_with(c, Method::Squad, t), rotation_with(c, Method::Slerp, t)), 1e-6f)
        << "t = " << t;
}

}  // namespace
}  // namespace qs::anim
