// The lecture's algebraic identities, on hand-picked and random quaternions.
#include <gtest/gtest.h>

#include <stdexcept>

#include "support/random_quat.h"

namespace qs::math {
namespace {

using test::QuatNear;
const Quat i{1, 0, 0, 0}, j{0, 1, 0, 0}, k{0, 0, 1, 0}, one{0, 0, 0, 1}, minus_one{0, 0, 0, -1};

Quat neg(Quat q) {
  return scale(q, -1.0f);
}

TEST(QuatAlgebra, SpecialProducts) {
  EXPECT_TRUE(equal(multiply(i, i), minus_one));
  EXPECT_TRUE(equal(multiply(j, j), minus_one));
  EXPECT_TRUE(equal(multiply(k, k), minus_one));
  EXPECT_TRUE(equal(multiply(multiply(i, j), k), minus_one));
  EXPECT_TRUE(equal(multiply(i, j), k));
  EXPECT_TRUE(equal(multiply(j, i), neg(k)));
  EXPECT_TRUE(equal(multiply(j, k), i));
  EXPECT_TRUE(equal(multiply(k, j), neg(i)));
  EXPECT_TRUE(equal(multiply(k, i), j));
  EXPECT_TRUE(equal(multiply(i, k), neg(j)));
}

TEST(QuatAlgebra, EqualityAddSubScale) {
  const Quat p{1, 2, 3, 4}, q{0.5f, -1, 2, -3};
  EXPECT_TRUE(equal(p, Quat{1, 2, 3, 4}));
  EXPECT_FALSE(equal(p, Quat{1, 2, 3, 4.5f}));
  EXPECT_FALSE(equal(p, Quat{1, 2, 3.5f, 4}));
  EXPECT_TRUE(equal(add(p, q), Quat{1.5f, 1, 5, 1}));
  EXPECT_TRUE(equal(sub(p, q), Quat{0.5f, 3, 1, 7}));
  EXPECT_TRUE(equal(scale(p, 2), Quat{2, 4, 6, 8}));
  EXPECT_TRUE(equal(pure({1, 2, 3}), Quat{1, 2, 3, 0}));
  EXPECT_TRUE(equal(real(5), Quat{0, 0, 0, 5}));
  // Scalar multiplication is commutative: (s)q = q(s) as quaternion products too.
  EXPECT_TRUE(QuatNear(multiply(real(3), p), multiply(p, real(3)), 0));
}

TEST(QuatAlgebra, HandComputedProduct) {
  // (1,2,3,4)(5,6,7,8): u×v = (2·7−3·6, 3·5−1·7, 1·6−2·5) = (−4, 8, −4);
  // a·v + b·u = 4(5,6,7) + 8(1,2,3) = (28, 40, 52); ab − u·v = 32 − 38 = −6.
  EXPECT_TRUE(equal(multiply({1, 2, 3, 4}, {5, 6, 7, 8}), Quat{24, 48, 48, -6}));
}

TEST(QuatAlgebra, MatrixFormAgreesWithCrossProductForm) {
  test::Rng rng;
  for (int n = 0; n < 10000; ++n) {
    const Quat p = rng.quat(), q = rng.quat();
    EXPECT_TRUE(QuatNear(multiply_matrix_form(p, q), multiply(p, q), 1e-5f));
  }
  // The matrix is the one printed in the lecture (row 0: p4 −p3 p2 p1).
  const Mat4Rows L = left_multiply_matrix({1, 2, 3, 4});
  const float expected[4][4] = {{4, -3, 2, 1}, {3, 4, -1, 2}, {-2, 1, 4, 3}, {-1, -2, -3, 4}};
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) EXPECT_EQ(L.rows[r][c], expected[r][c]);
}

TEST(QuatAlgebra, Identity) {
  test::Rng rng;
  for (int n = 0; n < 1000; ++n) {
    const Quat p = rng.quat();
    EXPECT_TRUE(equal(multiply(p, identity()), p));
    EXPECT_TRUE(equal(multiply(identity(), p), p));
  }
}

TEST(QuatAlgebra, NotCommutative) {
  test::Rng rng;
  int differ = 0;
  for (int n = 0; n < 1000; ++n) {
    const Quat p = rng.quat(), q = rng.quat();
    if (!near(multiply(p, q), multiply(q, p), 1e-3f)) ++differ;
  }
  EXPECT_GT(differ, 990);
}

TEST(QuatAlgebra, AssociativeAndDistributive) {
  test::Rng rng;
  for (int n = 0; n < 5000; ++n) {
    const Quat p = rng.quat(), q = rng.quat(), r = rng.quat();
    EXPECT_TRUE(QuatNear(multiply(multiply(p, q), r), multiply(p, multiply(q, r)), 1e-4f));
    EXPECT_TRUE(QuatNear(multiply(p, add(q, r)), add(multiply(p, q), multiply(p, r)), 1e-4f));
    EXPECT_TRUE(QuatNear(multiply(add(q, r), p), add(multiply(q, p), multiply(r, p)), 1e-4f));
  }
}

TEST(QuatAlgebra, ConjugateIdentities) {
  test::Rng rng;
  for (int n = 0; n < 5000; ++n) {
    const Quat p = rng.quat(), q = rng.quat();
    EXPECT_TRUE(QuatNear(conjugate(multiply(p, q)), multiply(conjugate(q), conjugate(p)), 1e-5f));
    EXPECT_TRUE(equal(conjugate(add(p, q)), add(conjugate(q), conjugate(p))));
    EXPECT_TRUE(equal(conjugate(conjugate(q)), q));
    EXPECT_TRUE(equal(conjugate(scale(q, 3)), scale(conjugate(q), 3)));
    EXPECT_TRUE(QuatNear(add(q, conjugate(q)), real(2 * q.w), 0));
    const Quat qq = multiply(q, conjugate(q));
    EXPECT_TRUE(QuatNear(qq, real(norm_squared(q)), 1e-5f));
    EXPECT_TRUE(QuatNear(multiply(conjugate(q), q), qq, 1e-5f));
  }
}

TEST(QuatAlgebra, Norm) {
  EXPECT_FLOAT_EQ(norm({1, 2, 2, 4}), 5.0f);
  test::Rng rng;
  for (int n = 0; n < 5000; ++n) {
    const Quat p = rng.quat(), q = rng.quat();
    EXPECT_NEAR(norm(multiply(p, q)), norm(p) * norm(q), 1e-5f * norm(p) * norm(q));
    EXPECT_EQ(norm(conjugate(q)), norm(q));
    EXPECT_TRUE(is_unit(normalize(q)));
  }
  EXPECT_TRUE(is_unit({0, 0, 0, 1}));
  EXPECT_FALSE(is_unit({0, 0, 0, 1.01f}));
  EXPECT_THROW(normalize({0, 0, 0, 0}), std::domain_error);
}

TEST(QuatAlgebra, Inverse) {
  test::Rng rng;
  for (int n = 0; n < 5000; ++n) {
    const Quat p = rng.quat(), q = rng.quat();
    EXPECT_TRUE(QuatNear(multiply(q, inverse(q)), one, 1e-5f));
    EXPECT_TRUE(QuatNear(multiply(inverse(q), q), one, 1e-5f));
    EXPECT_TRUE(QuatNear(inverse(inverse(q)), q, 1e-4f));
    EXPECT_TRUE(QuatNear(inverse(multiply(p, q)), multiply(inverse(q), inverse(p)), 1e-4f));
  }
  EXPECT_THROW(inverse({0, 0, 0, 0}), std::domain_error);
}

TEST(QuatAlgebra, DotMatchesNormsAndAngle) {
  const Quat p = from_axis_angle({0, 1, 0}, 0.0f), q = from_axis_angle({0, 1, 0}, 1.0f);
  // Both unit, 4D angle between them is half the rotation angle: cos(0.5).
  EXPECT_NEAR(dot(p, q), std::cos(0.5f), 1e-7f);
  EXPECT_EQ(dot({1, 2, 3, 4}, {5, 6, 7, 8}), 70.0f);
}

TEST(QuatAlgebra, PolarForm) {
  test::Rng rng;
  for (int n = 0; n < 5000; ++n) {
    const Quat q = rng.unit_quat();
    const Polar p = to_polar(q);
    EXPECT_GE(p.theta, 0.0f);
    EXPECT_LE(p.theta, float(M_PI));
    EXPECT_NEAR(glm::length(p.n), 1.0f, 1e-6f);
    EXPECT_TRUE(QuatNear(from_polar(p), q, 1e-6f));
    // q* = (sin(−θ)n, cos(−θ))
    EXPECT_TRUE(QuatNear(from_polar({-p.theta, p.n}), conjugate(q), 1e-6f));
  }
  const Polar id = to_polar(identity());
  EXPECT_EQ(id.theta, 0.0f);
  EXPECT_NEAR(to_polar({0, 0, 0, -1}).theta, float(M_PI), 1e-7f);
}

TEST(QuatAlgebra, GlmConversionKeepsComponentOrder) {
  const Quat q{0.1f, 0.2f, 0.3f, 0.9f};
  const glm::quat g = to_glm(q);
  EXPECT_EQ(g.x, 0.1f);
  EXPECT_EQ(g.w, 0.9f);
  EXPECT_TRUE(equal(from_glm(g), q));
}

TEST(QuatAlgebra, ProductAgreesWithGlm) {
  test::Rng rng;
  for (int n = 0; n < 5000; ++n) {
    const Quat p = rng.quat(), q = rng.quat();
    EXPECT_TRUE(QuatNear(multiply(p, q), from_glm(to_glm(p) * to_glm(q)), 1e-4f));
    EXPECT_TRUE(QuatNear(conjugate(q), from_glm(glm::conjugate(to_glm(q))), 0));
    EXPECT_NEAR(norm(q), glm::length(to_glm(q)), 1e-5f);
    EXPECT_NEAR(dot(p, q), glm::dot(to_glm(p), to_glm(q)), 1e-4f);
    EXPECT_TRUE(QuatNear(inverse(q), from_glm(glm::inverse(to_glm(q))), 1e-5f));
  }
}

}  // namespace
}  // namespace qs::math
