// The exponential map: log, exp and pow against their closed forms (q = (sin θ·n, cos θ) = exp((θn, 0))),
// the identities exp(log q) = q and pow(q, t) = slerp(e, q, t), and the edge cases of the axis.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "math/quat.h"
#include "support/random_quat.h"

namespace qs::math {
namespace {

using test::QuatNear;
constexpr float kPi = std::numbers::pi_v<float>;

TEST(QuatExpLog, LogIsHalfTheAngleAlongTheAxis) {
  // 90° about z: q = (0, 0, sin 45°, cos 45°), log q = (0, 0, π/4, 0).
  EXPECT_TRUE(QuatNear(log(from_axis_angle({0, 0, 1}, kPi / 2)), {0, 0, kPi / 4, 0}, 1e-7f));
  // 120° about (1, 1, 1)/√3: log q = (π/3)·n.
  const float c = kPi / 3 / std::sqrt(3.0f);
  EXPECT_TRUE(QuatNear(log(from_axis_angle({1, 1, 1}, 2 * kPi / 3)), {c, c, c, 0}, 1e-6f));
  // 180° about x: q = (1, 0, 0, 0) (w = 0), log q = (π/2, 0, 0, 0).
  EXPECT_TRUE(QuatNear(log(Quat{1, 0, 0, 0}), {kPi / 2, 0, 0, 0}, 1e-7f));
  // w < 0: θ ∈ (π/2, π]. q = (sin 135°·y, cos 135°) gives (0, 3π/4, 0, 0).
  const float s = std::sin(3 * kPi / 4), w = std::cos(3 * kPi / 4);
  EXPECT_TRUE(QuatNear(log(Quat{0, s, 0, w}), {0, 3 * kPi / 4, 0, 0}, 1e-6f));
}

TEST(QuatExpLog, ExpOfAPureQuaternion) {
  // exp((π/2·x, 0)) = (sin(π/2)·x, cos(π/2)) = (1, 0, 0, 0).
  EXPECT_TRUE(QuatNear(exp(Quat{kPi / 2, 0, 0, 0}), {1, 0, 0, 0}, 1e-7f));
  // exp((0.3, −0.4, 0, 0)): θ = 0.5, n = (0.6, −0.8, 0).
  const float s = std::sin(0.5f);
  EXPECT_TRUE(QuatNear(exp(Quat{0.3f, -0.4f, 0, 0}), {0.6f * s, -0.8f * s, 0, std::cos(0.5f)}, 1e-7f));
  // A real part scales by e^a: exp((0, 0, 0, 1)) = (0, 0, 0, e).
  EXPECT_TRUE(QuatNear(exp(Quat{0, 0, 0, 1}), {0, 0, 0, std::numbers::e_v<float>}, 1e-6f));
  EXPECT_TRUE(QuatNear(exp(Quat{0, 0, kPi / 2, std::log(2.0f)}), {0, 0, 2, 0}, 1e-6f));
}

TEST(QuatExpLog, ExpOfLogIsTheQuaternion) {
  test::Rng rng(11);
  for (int i = 0; i < 10000; ++i) {
    const Quat q = rng.unit_quat();  // both hemispheres
    const Quat l = log(q);
    EXPECT_EQ(l.w, 0.0f);
    EXPECT_LE(norm(l), kPi * (1 + 1e-6f));
    EXPECT_TRUE(QuatNear(exp(l), q, 2e-6f)) << i;
  }
}

TEST(QuatExpLog, Identity) {
  EXPECT_TRUE(equal(log(identity()), {0, 0, 0, 0}));
  EXPECT_TRUE(equal(exp({0, 0, 0, 0}), identity()));
  for (float t : {-2.0f, 0.0f, 0.5f, 1.0f, 3.0f}) EXPECT_TRUE(equal(pow(identity(), t), identity()));
  // −e is the identity rotation with θ = π and no axis: log picks x; exp(log(−e)) is −e again.
  EXPECT_TRUE(equal(log(Quat{0, 0, 0, -1}), {kPi, 0, 0, 0}));
  EXPECT_TRUE(QuatNear(exp(log(Quat{0, 0, 0, -1})), {0, 0, 0, -1}, 1e-7f));
}

TEST(QuatExpLog, UnitAxisEdgeCases) {
  for (glm::vec3 n : {glm::vec3(1, 0, 0), glm::vec3(0, 1, 0), glm::vec3(0, 0, 1), glm::vec3(0, 0, -1)}) {
    // Angle 0: log 0, exp back to e.
    const Quat e = from_axis_angle(n, 0.0f);
    EXPECT_TRUE(equal(log(e), {0, 0, 0, 0}));
    // Angle π: q = (n, 0) up to float cos(π/2) ≈ −4e-8; log = (π/2·n, 0).
    const Quat half_turn = from_axis_angle(n, kPi);
    EXPECT_TRUE(QuatNear(log(half_turn), pure(n * (kPi / 2)), 1e-6f));
    EXPECT_TRUE(QuatNear(exp(log(half_turn)), half_turn, 1e-7f));
    // Tiny angles keep their full relative precision (θ/sin θ → 1, no 0/0).
    for (float a : {1e-3f, 1e-8f, 1e-20f, 1e-37f}) {
      const Quat q = from_axis_angle(n, a);
      const Quat l = log(q);
      EXPECT_EQ(l.w, 0.0f);
      EXPECT_NEAR(std::hypot(l.x, l.y, l.z), a / 2, 1e-6f * a) << a;  // hypot: a² would underflow
      EXPECT_TRUE(QuatNear(exp(l), q, 1e-7f));
      const Quat half = log(pow(q, 0.5f));
      EXPECT_NEAR(std::hypot(half.x, half.y, half.z), a / 4, 1e-6f * a) << a;
    }
  }
  // A denormal vector part: still finite.
  const Quat d{1e-40f, 0, 0, 1};
  EXPECT_TRUE(std::isfinite(log(d).x));
  EXPECT_NEAR(log(d).x, 1e-40f, 1e-45f);
}

TEST(QuatExpLog, PowIsSlerpFromIdentity) {
  test::Rng rng(12);
  for (int i = 0; i < 5000; ++i) {
    Quat q = rng.unit_quat();
    if (q.w < 0) q = scale(q, -1);  // slerp takes the shorter arc: pow agrees for w ≥ 0
    const float t = rng.uniform(0, 1);
    EXPECT_TRUE(QuatNear(pow(q, t), slerp(identity(), q, t), 2e-6f)) << i;
  }
  // Closed form: (60° about y)^t is 60t° about y.
  const Quat q = from_axis_angle({0, 1, 0}, kPi / 3);
  for (float t : {0.0f, 0.25f, 1.0f, 2.0f, -1.0f})
    EXPECT_TRUE(QuatNear(pow(q, t), from_axis_angle({0, 1, 0}, t * kPi / 3), 1e-6f)) << t;
  // pow(q, 1/2)² = q, pow(q, −1) = q*.
  const Quat r = normalize({0.2f, -0.5f, 0.4f, 0.7f});
  EXPECT_TRUE(QuatNear(multiply(pow(r, 0.5f), pow(r, 0.5f)), r, 1e-6f));
  EXPECT_TRUE(QuatNear(pow(r, -1.0f), conjugate(r), 1e-6f));
  // w < 0: pow goes the long way, slerp the short one (−q): same at t = 1 up to sign, not between.
  const Quat far = scale(from_axis_angle({1, 0, 0}, kPi / 2), -1);  // w < 0
  EXPECT_TRUE(QuatNear(pow(far, 1.0f), far, 1e-6f));
  EXPECT_TRUE(QuatNear(pow(far, 0.5f), from_axis_angle({1, 0, 0}, -3 * kPi / 4), 1e-6f));  // −135°
  EXPECT_TRUE(QuatNear(slerp(identity(), far, 0.5f), from_axis_angle({1, 0, 0}, kPi / 4), 1e-6f));  // 45°
}

TEST(QuatExpLog, SlerpArcIsSlerpInOneHemisphereAndDoesNotFlip) {
  test::Rng rng(13);
  for (int i = 0; i < 2000; ++i) {
    const Quat a = rng.unit_quat();
    Quat b = rng.unit_quat();
    if (dot(a, b) < 0) b = scale(b, -1);
    const float t = rng.uniform(0, 1);
    EXPECT_TRUE(QuatNear(slerp_arc(a, b, t), slerp(a, b, t), 4e-6f)) << i;
    // Across hemispheres it keeps b as given: at t = 1 it is b, not −b.
    EXPECT_TRUE(QuatNear(slerp_arc(a, scale(b, -1), 1.0f), scale(b, -1), 4e-6f));
  }
}

// On one great circle with equal spacing (q_i = exp(i·L)) both neighbours are symmetric:
// log(q_i⁻¹q_i+1) = L = −log(q_i⁻¹q_i−1), so s_i = q_i and squad is slerp.
TEST(QuatSquad, ControlOnAGreatCircleIsTheKey) {
  const Quat l = pure(glm::vec3(0.1f, -0.3f, 0.2f));
  const Quat q0 = exp(scale(l, 2)), q1 = exp(scale(l, 3)), q2 = exp(scale(l, 4));
  EXPECT_TRUE(QuatNear(squad_control(q0, q1, q2), q1, 1e-6f));
  EXPECT_TRUE(QuatNear(squad_control(q0, q1, scale(q2, -1)), q1, 1e-6f));  // neighbours are flipped
  // Unequal durations bend the control even on a great circle: the speed changes at the key.
  EXPECT_FALSE(near(squad_control(q0, q1, q2, 1.0f, 3.0f), q1, 1e-3f));
  const Quat s2 = squad_control(q1, q2, exp(scale(l, 5)));
  for (float u : {0.0f, 0.2f, 0.5f, 0.9f, 1.0f})
    EXPECT_TRUE(QuatNear(squad(q1, q2, q1, s2, u), slerp(q1, q2, u), 2e-6f)) << u;
}

TEST(QuatSquad, PassesThroughItsKeys) {
  test::Rng rng(14);
  for (int i = 0; i < 200; ++i) {
    const Quat q0 = rng.unit_quat(), s0 = rng.unit_quat(), s1 = rng.unit_quat();
    Quat q1 = rng.unit_quat();
    if (dot(q0, q1) < 0) q1 = scale(q1, -1);
    EXPECT_TRUE(QuatNear(squad(q0, q1, s0, s1, 0.0f), q0, 2e-6f));
    EXPECT_TRUE(QuatNear(squad(q0, q1, s0, s1, 1.0f), q1, 2e-6f));
  }
}

// Equal spacing: the weighted control is the textbook s = q·exp(−(log(q⁻¹q+) + log(q⁻¹q−))/4).
TEST(QuatSquad, EqualSpacingIsTheTextbookControl) {
  test::Rng rng(15);
  for (int i = 0; i < 500; ++i) {
    const Quat q = rng.unit_quat();
    Quat prev = rng.unit_quat(), next = rng.unit_quat();
    if (dot(q, prev) < 0) prev = scale(prev, -1);
    if (dot(q, next) < 0) next = scale(next, -1);
    const Quat a = log(multiply(inverse(q), next)), b = log(multiply(inverse(q), prev));
    const Quat textbook = multiply(q, exp(scale(add(a, b), -0.25f)));
    EXPECT_TRUE(QuatNear(squad_control(prev, q, next, 0.7f, 0.7f), textbook, 2e-6f)) << i;
  }
}

}  // namespace
}  // namespace qs::math
