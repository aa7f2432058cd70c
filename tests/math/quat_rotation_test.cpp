// Rotation operator, axis-angle both ways, composition.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include <glm/gtx/rotate_vector.hpp>

#include "support/random_quat.h"

namespace qs::math {
namespace {

using test::QuatNear;
using test::VecNear;

TEST(QuatRotation, QuarterTurnsAboutAxes) {
  const float h = float(M_PI) / 2;
  // Right-hand rule about +z: x → y.
  EXPECT_TRUE(VecNear(rotate(from_axis_angle({0, 0, 1}, h), {1, 0, 0}), {0, 1, 0}, 1e-6f));
  EXPECT_TRUE(VecNear(rotate(from_axis_angle({1, 0, 0}, h), {0, 1, 0}), {0, 0, 1}, 1e-6f));
  EXPECT_TRUE(VecNear(rotate(from_axis_angle({0, 1, 0}, h), {0, 0, 1}), {1, 0, 0}, 1e-6f));
}

TEST(QuatRotation, OperatorMatchesExpandedFormAndRodrigues) {
  test::Rng rng;
  for (int n = 0; n < 10000; ++n) {
    const glm::vec3 axis = glm::normalize(rng.vec());
    const float angle = rng.uniform(-6.3f, 6.3f);
    const Quat q = from_axis_angle(axis, angle);
    const glm::vec3 v = rng.vec();
    const glm::vec3 a = rotate(q, v);
    EXPECT_TRUE(VecNear(a, rotate_expanded(q, v), 1e-4f));
    // Lecture: R_n(v) = cos θ v + (1 − cos θ)(n·v)n + sin θ (n × v)
    const glm::vec3 rodrigues = std::cos(angle) * v + (1 - std::cos(angle)) * glm::dot(axis, v) * axis +
                                std::sin(angle) * glm::cross(axis, v);
    EXPECT_TRUE(VecNear(a, rodrigues, 1e-4f));
    EXPECT_TRUE(VecNear(a, to_glm(q) * v, 1e-4f));
    EXPECT_TRUE(VecNear(a, glm::rotate(v, angle, axis), 1e-4f));
    // Rotation preserves length.
    EXPECT_NEAR(glm::length(a), glm::length(v), 1e-5f * std::max(1.0f, glm::length(v)));
  }
}

TEST(QuatRotation, AxisIsNormalizedLikeXMQuaternionRotationAxis) {
  const Quat a = from_axis_angle({1, 1, 2}, 0.7f);
  const Quat b = from_axis_angle(glm::normalize(glm::vec3(1, 1, 2)), 0.7f);
  EXPECT_TRUE(QuatNear(a, b, 1e-7f));
  EXPECT_TRUE(is_unit(a, 1e-6f));
  EXPECT_TRUE(
      QuatNear(from_axis_angle({0, 5, 0}, 0.3f), from_glm(glm::angleAxis(0.3f, glm::vec3(0, 1, 0))), 1e-7f));
}

TEST(QuatRotation, BadAxisOrAngleIsAnError) {
  const float inf = std::numeric_limits<float>::infinity();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THROW(from_axis_angle({0, 0, 0}, 1.0f), std::domain_error);
  EXPECT_THROW(from_axis_angle({inf, 0, 0}, 1.0f), std::domain_error);
  EXPECT_THROW(from_axis_angle({nan, 1, 0}, 1.0f), std::domain_error);
  EXPECT_THROW(from_axis_angle({0, 1, 0}, nan), std::domain_error);
}

TEST(QuatRotation, ToAxisAngleRoundTrip) {
  test::Rng rng;
  for (int n = 0; n < 10000; ++n) {
    const Quat q = rng.unit_quat();
    const AxisAngle aa = to_axis_angle(q);
    EXPECT_GE(aa.radians, 0.0f);
    EXPECT_LE(aa.radians, float(M_PI) + 1e-6f);
    EXPECT_NEAR(glm::length(aa.axis), 1.0f, 1e-6f);
    const Quat back = from_axis_angle(aa.axis, aa.radians);
    const Quat rep = q.w < 0 ? scale(q, -1) : q;  // the w ≥ 0 representative
    EXPECT_TRUE(QuatNear(back, rep, 2e-6f));
  }
  // −q gives the same axis and angle as q.
  const Quat q = from_axis_angle({0, 1, 0}, 2.0f);
  const AxisAngle a = to_axis_angle(q), b = to_axis_angle(scale(q, -1));
  EXPECT_NEAR(a.radians, 2.0f, 1e-6f);
  EXPECT_NEAR(b.radians, 2.0f, 1e-6f);
  EXPECT_TRUE(VecNear(a.axis, b.axis, 1e-6f));
  // A rotation by 3π/2 about +y is the same as π/2 about −y: angle in [0, π].
  const AxisAngle c = to_axis_angle(from_axis_angle({0, 1, 0}, 1.5f * float(M_PI)));
  EXPECT_NEAR(c.radians, 0.5f * float(M_PI), 1e-6f);
  EXPECT_TRUE(VecNear(c.axis, {0, -1, 0}, 1e-6f));
  const AxisAngle id = to_axis_angle(identity());
  EXPECT_EQ(id.radians, 0.0f);
}

TEST(QuatRotation, Composition) {
  test::Rng rng;
  for (int n = 0; n < 10000; ++n) {
    const Quat p = rng.unit_quat(), q = rng.unit_quat();
    const glm::vec3 v = rng.vec();
    // R_q(R_p(v)) = R_qp(v)
    EXPECT_TRUE(VecNear(rotate(q, rotate(p, v)), rotate(multiply(q, p), v), 1e-4f));
    EXPECT_TRUE(QuatNear(compose(p, q), multiply(q, p), 0));
    // pq is a unit quaternion too.
    EXPECT_TRUE(is_unit(multiply(p, q), 1e-5f));
  }
}

}  // namespace
}  // namespace qs::math
