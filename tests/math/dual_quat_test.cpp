// Unit dual quaternions against identities and against the matrices they stand for.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "math/affine.h"
#include "math/dual_quat.h"
#include "support/random_quat.h"

namespace qs::math {
namespace {

using test::QuatNear;
using test::VecNear;

glm::vec3 apply(const glm::mat4& m, glm::vec3 p) {
  return glm::vec3(m * glm::vec4(p, 1.0f));
}

TEST(DualQuat, IdentityMovesNothing) {
  const DualQuat e = dq_identity();
  EXPECT_EQ(dq_transform_point(e, {1, 2, 3}), glm::vec3(1, 2, 3));
  EXPECT_EQ(dq_translation(e), glm::vec3(0.0f));
}

TEST(DualQuat, PureTranslationByHand) {
  // r = 1, d = ½ (t, 0): p' = p + 2·(1·d⃗) = p + t.
  const DualQuat q = dq_from_rotation_translation(identity(), {2, -4, 6});
  EXPECT_TRUE(QuatNear(q.dual, {1, -2, 3, 0}, 0));
  EXPECT_EQ(dq_transform_point(q, {1, 1, 1}), glm::vec3(3, -3, 7));
  EXPECT_EQ(dq_transform_vector(q, {1, 1, 1}), glm::vec3(1, 1, 1));  // directions ignore translation
}

TEST(DualQuat, QuarterTurnThenTranslateByHand) {
  // 90° about z takes (1, 0, 0) to (0, 1, 0); then + (10, 0, 0) gives (10, 1, 0).
  const DualQuat q = dq_from_rotation_translation(from_axis_angle({0, 0, 1}, float(M_PI / 2)), {10, 0, 0});
  EXPECT_TRUE(VecNear(dq_transform_point(q, {1, 0, 0}), {10, 1, 0}, 1e-6f));
  EXPECT_TRUE(VecNear(dq_transform_vector(q, {1, 0, 0}), {0, 1, 0}, 1e-6f));
  EXPECT_TRUE(VecNear(dq_translation(q), {10, 0, 0}, 1e-6f));
}

TEST(DualQuat, UnitAfterConstruction) {
  test::Rng rng;
  for (int n = 0; n < 1000; ++n) {
    const DualQuat q = dq_from_rotation_translation(rng.unit_quat(), rng.vec());
    EXPECT_NEAR(norm(q.real), 1.0f, 1e-6f);
    EXPECT_NEAR(dot(q.real, q.dual), 0.0f, 1e-5f);  // the unit condition r·d = 0
  }
}

TEST(DualQuat, AgreesWithTheAffineMatrix) {
  test::Rng rng;
  for (int n = 0; n < 2000; ++n) {
    const Quat r = rng.unit_quat();
    const glm::vec3 t = rng.vec(), p = rng.vec();
    const glm::mat4 m = affine_transformation(glm::vec3(1.0f), r, t);
    const DualQuat q = dq_from_rotation_translation(r, t);
    EXPECT_TRUE(VecNear(dq_transform_point(q, p), apply(m, p), 2e-5f));
    EXPECT_TRUE(VecNear(dq_transform_vector(q, p), glm::mat3(m) * p, 2e-5f));
    const glm::mat4 back = dq_to_matrix(q);
    for (int c = 0; c < 4; ++c)
      for (int k = 0; k < 4; ++k) EXPECT_NEAR(back[c][k], m[c][k], 2e-6f);
  }
}

TEST(DualQuat, FromRigidMatrixRoundTrips) {
  test::Rng rng;
  for (int n = 0; n < 2000; ++n) {
    const glm::mat4 m = affine_transformation(glm::vec3(1.0f), rng.unit_quat(), rng.vec());
    ASSERT_TRUE(is_rigid(m));
    const glm::vec3 p = rng.vec();
    EXPECT_TRUE(VecNear(dq_transform_point(dq_from_rigid_matrix(m), p), apply(m, p), 2e-5f));
  }
}

TEST(DualQuat, MultiplyIsMatrixProduct) {
  test::Rng rng;
  for (int n = 0; n < 1000; ++n) {
    const Quat ra = rng.unit_quat(), rb = rng.unit_quat();
    const glm::vec3 ta = rng.vec(), tb = rng.vec(), p = rng.vec();
    const glm::mat4 ab =
        affine_transformation(glm::vec3(1), ra, ta) * affine_transformation(glm::vec3(1), rb, tb);
    const DualQuat q =
        dq_multiply(dq_from_rotation_translation(ra, ta), dq_from_rotation_translation(rb, tb));
    EXPECT_TRUE(VecNear(dq_transform_point(q, p), apply(ab, p), 1e-4f));
  }
}

TEST(DualQuat, ConjugateIsTheInverse) {
  test::Rng rng;
  for (int n = 0; n < 500; ++n) {
    const DualQuat q = dq_from_rotation_translation(rng.unit_quat(), rng.vec());
    const glm::vec3 p = rng.vec();
    EXPECT_TRUE(VecNear(dq_transform_point(dq_conjugate(q), dq_transform_point(q, p)), p, 1e-4f));
  }
}

TEST(DualQuat, NormalizeDividesByTheRealNorm) {
  const DualQuat q = dq_from_rotation_translation(from_axis_angle({1, 2, 3}, 0.7f), {1, 2, 3});
  const DualQuat big{scale(q.real, 3.0f), scale(q.dual, 3.0f)};
  const DualQuat n = dq_normalize(big);
  EXPECT_TRUE(QuatNear(n.real, q.real, 1e-6f));
  EXPECT_TRUE(QuatNear(n.dual, q.dual, 1e-6f));
}

TEST(DualQuat, IsRigidRejectsScaleShearAndReflection) {
  EXPECT_TRUE(is_rigid(glm::mat4(1.0f)));
  EXPECT_FALSE(is_rigid(glm::scale(glm::mat4(1.0f), glm::vec3(1.0f, 1.01f, 1.0f))));
  EXPECT_FALSE(is_rigid(glm::scale(glm::mat4(1.0f), glm::vec3(-1.0f, 1.0f, 1.0f))));
  glm::mat4 shear(1.0f);
  shear[1][0] = 0.1f;
  EXPECT_FALSE(is_rigid(shear));
}

}  // namespace
}  // namespace qs::math
