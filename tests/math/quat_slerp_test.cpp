// Slerp: shortest path, exact endpoints, unit length, accuracy against a double-precision reference.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "support/random_quat.h"

namespace qs::math {
namespace {

using test::QuatNear;
using D4 = std::array<double, 4>;

D4 to_d(Quat q) {
  return {q.x, q.y, q.z, q.w};
}

// Reference slerp in double, shortest path, from the lecture's formula.
D4 slerp_reference(D4 a, D4 b, double t) {
  double d = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
  if (d < 0) {
    for (double& c : b) c = -c;
    d = -d;
  }
  D4 perp;
  for (int i = 0; i < 4; ++i) perp[i] = b[i] - d * a[i];
  const double s = std::sqrt(perp[0] * perp[0] + perp[1] * perp[1] + perp[2] * perp[2] + perp[3] * perp[3]);
  const double theta = std::atan2(s, d);
  D4 r;
  if (s < 1e-12) {
    for (int i = 0; i < 4; ++i) r[i] = a[i] + t * (b[i] - a[i]);
  } else {
    const double c1 = std::sin((1 - t) * theta) / s, c2 = std::sin(t * theta) / s;
    for (int i = 0; i < 4; ++i) r[i] = c1 * a[i] + c2 * b[i];
  }
  const double n = std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2] + r[3] * r[3]);
  for (double& c : r) c /= n;
  return r;
}

// Angle on the unit 4-sphere between two quaternions (as 4D unit vectors), via the chord length.
double angle_between(D4 a, D4 b) {
  double chord2 = 0;
  for (int i = 0; i < 4; ++i) chord2 += (a[i] - b[i]) * (a[i] - b[i]);
  return 2.0 * std::asin(std::min(1.0, std::sqrt(chord2) / 2.0));
}

TEST(QuatSlerp, ExactEndpoints) {
  test::Rng rng;
  for (int n = 0; n < 1000; ++n) {
    const Quat a = rng.unit_quat(), b = rng.unit_quat();
    EXPECT_TRUE(equal(slerp(a, b, 0.0f), a));
    const Quat b_short = dot(a, b) < 0 ? scale(b, -1) : b;
    EXPECT_TRUE(equal(slerp(a, b, 1.0f), b_short));
  }
}

TEST(QuatSlerp, TakesTheShortestPath) {
  const Quat a = from_axis_angle({0, 1, 0}, 0.0f);
  const Quat b =
      scale(from_axis_angle({0, 1, 0}, 0.5f), -1.0f);  // same rotation as +0.5 rad, other hemisphere
  const Quat mid = slerp(a, b, 0.5f);
  EXPECT_NEAR(to_axis_angle(mid).radians, 0.25f, 1e-6f);
}

TEST(QuatSlerp, MidpointOfQuarterTurn) {
  const Quat a = identity(), b = from_axis_angle({0, 0, 1}, float(M_PI) / 2);
  EXPECT_TRUE(QuatNear(slerp(a, b, 0.5f), from_axis_angle({0, 0, 1}, float(M_PI) / 4), 1e-7f));
  // Matches GLM's slerp (which also takes the short path).
  for (float t : {0.1f, 0.3f, 0.77f})
    EXPECT_TRUE(QuatNear(slerp(a, b, t), from_glm(glm::slerp(to_glm(a), to_glm(b), t)), 1e-6f));
}

struct Pair {
  Quat a, b;
};

void expect_accurate(const Pair& p, float t, double& worst_angle, double& worst_unit) {
  const Quat r = slerp(p.a, p.b, t);
  const D4 ref = slerp_reference(to_d(p.a), to_d(p.b), t);
  worst_angle = std::max(worst_angle, angle_between(to_d(r), ref));
  worst_unit = std::max(worst_unit, std::fabs(double(norm(r)) - 1.0));
}

TEST(QuatSlerp, AccuracyAgainstDoubleReference) {
  test::Rng rng(99);
  std::vector<Pair> pairs;
  for (int n = 0; n < 20000; ++n) pairs.push_back({rng.unit_quat(), rng.unit_quat()});
  for (int n = 0; n < 2000; ++n) {
    const Quat a = rng.unit_quat();
    pairs.push_back({a, scale(a, -1.0f)});  // antipodal: the same rotation
    // 1e-7 rad apart
    const Quat tiny = from_axis_angle(glm::normalize(rng.vec()), 2e-7f);
    pairs.push_back({a, multiply(tiny, a)});
    // nearly antipodal
    pairs.push_back({a, scale(multiply(from_axis_angle(glm::normalize(rng.vec()), 1e-3f), a), -1.0f)});
    // around the nlerp threshold
    pairs.push_back({a, multiply(from_axis_angle(glm::normalize(rng.vec()), 2e-3f), a)});
  }
  double worst_angle = 0, worst_unit = 0;
  for (const Pair& p : pairs)
    for (float t : {0.0f, 1e-6f, 0.1f, 0.25f, 0.5f, 0.7f, 0.9999f, 1.0f})
      expect_accurate(p, t, worst_angle, worst_unit);
  for (int n = 0; n < 20000; ++n)
    expect_accurate(pairs[n % pairs.size()], rng.uniform(0, 1), worst_angle, worst_unit);
  EXPECT_LE(worst_angle, 2.5e-7);
  EXPECT_LE(worst_unit, 2.5e-7);
  std::printf("slerp: worst 4D angle error %.3g rad, worst |norm-1| %.3g\n", worst_angle, worst_unit);
}

}  // namespace
}  // namespace qs::math
