// Quaternion ↔ matrix: the lecture's row-vector matrix, GLM's column-vector matrix, the robust inverse
// conversion and the lecture's fragile one.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "support/random_quat.h"

namespace qs::math {
namespace {

using test::VecNear;

// Angle (radians) of the rotation that takes q to r, computed in double from the chord between the
// (renormalized) 4D unit vectors — acos(q·r) would turn a 1e-7 norm difference into a 1e-3 "angle".
double rotation_angle_between(Quat q, Quat r) {
  const double a[4] = {q.x, q.y, q.z, q.w}, b[4] = {r.x, r.y, r.z, r.w};
  double na = 0, nb = 0, dot = 0;
  for (int i = 0; i < 4; ++i) na += a[i] * a[i], nb += b[i] * b[i], dot += a[i] * b[i];
  const double sign = dot < 0 ? -1.0 : 1.0;  // q and −q are the same rotation
  double chord2 = 0;
  for (int i = 0; i < 4; ++i) {
    const double d = a[i] / std::sqrt(na) - sign * b[i] / std::sqrt(nb);
    chord2 += d * d;
  }
  return 4.0 * std::asin(std::min(1.0, std::sqrt(chord2) / 2.0));  // 4D angle × 2 = rotation angle
}

TEST(QuatMatrix, RowMatrixActsOnRowVectors) {
  test::Rng rng;
  for (int n = 0; n < 5000; ++n) {
    const Quat q = rng.unit_quat();
    const glm::vec3 v = rng.vec();
    const Mat3Rows Q = to_row_matrix(q);
    glm::vec3 vq(0.0f);  // v·Q
    for (int c = 0; c < 3; ++c) vq[c] = v.x * Q.rows[0][c] + v.y * Q.rows[1][c] + v.z * Q.rows[2][c];
    EXPECT_TRUE(VecNear(vq, rotate(q, v), 1e-4f));
    // GLM matrix is the transpose and acts on column vectors: M·v = v·Q.
    EXPECT_TRUE(VecNear(to_matrix(q) * v, vq, 1e-4f));
    const glm::mat3 g = glm::mat3_cast(to_glm(q));
    for (int c = 0; c < 3; ++c)
      for (int r = 0; r < 3; ++r) EXPECT_NEAR(to_matrix(q)[c][r], g[c][r], 1e-6f);
  }
}

glm::mat3 axis_turn(glm::vec3 axis, float radians) {
  return glm::mat3(glm::rotate(glm::mat4(1.0f), radians, axis));
}

TEST(QuatMatrix, RobustConversionIsExactOnSpecialRotations) {
  EXPECT_TRUE(equal(from_matrix(glm::mat3(1.0f)), identity()));
  const glm::vec3 axes[] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {-1, 0, 0}, {0, -1, 0}, {0, 0, -1}};
  for (glm::vec3 axis : axes) {
    for (float turn : {0.5f * float(M_PI), float(M_PI), 1.5f * float(M_PI)}) {
      const glm::mat3 m = axis_turn(axis, turn);
      const Quat q = from_matrix(m);
      EXPECT_TRUE(std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z) && std::isfinite(q.w));
      EXPECT_LE(rotation_angle_between(q, from_axis_angle(axis, turn)), 1e-6) << turn;
      for (int c = 0; c < 3; ++c) EXPECT_TRUE(VecNear(to_matrix(q)[c], m[c], 1e-6f));
    }
  }
}

TEST(QuatMatrix, RobustConversionRoundTripsRandomRotations) {
  test::Rng rng(777);
  double worst = 0;
  for (int n = 0; n < 100000; ++n) {
    const Quat q = rng.unit_quat();
    worst = std::max(worst, rotation_angle_between(from_matrix(to_matrix(q)), q));
  }
  EXPECT_LE(worst, 1e-6);
}

TEST(QuatMatrix, AgreesWithGlmQuatCast) {
  test::Rng rng(5);
  for (int n = 0; n < 5000; ++n) {
    const Quat q = rng.unit_quat();
    EXPECT_LE(rotation_angle_between(from_matrix(to_matrix(q)), from_glm(glm::quat_cast(to_matrix(q)))),
              1e-5);
  }
}

TEST(QuatMatrix, LectureFormulaFailsAtIdentity) {
  // q1 = √(1 − 1 − 1 + 1)/2 = 0, then every other component divides by 4q1 = 0.
  const Quat q = from_row_matrix_lecture(to_row_matrix(identity()));
  EXPECT_FALSE(std::isfinite(q.y) && std::isfinite(q.z) && std::isfinite(q.w));
  // ...while it does work away from x = 0, e.g. a half-turn about x.
  const Quat half_x = from_axis_angle({1, 0, 0}, float(M_PI));
  EXPECT_LE(rotation_angle_between(from_row_matrix_lecture(to_row_matrix(half_x)), half_x), 1e-6);
}

}  // namespace
}  // namespace qs::math
