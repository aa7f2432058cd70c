// LBS and DQS: hand-computed blends, DQS against the paper's formula written out here in double
// (Kavan et al. 2007, DLB then the rigid matrix of the unit dual quaternion), the agreement of both on
// vertices bound to one joint, and the scale fallback.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "anim/skinning.h"
#include "math/affine.h"
#include "support/random_quat.h"

namespace qs::anim {
namespace {

using J = std::array<std::uint16_t, 4>;

struct Out {
  std::vector<glm::vec3> p, n;
};

Out run(bool dqs, std::span<const glm::mat4> palette, std::vector<glm::vec3> pos, std::vector<glm::vec3> nrm,
        std::vector<J> joints, std::vector<glm::vec4> weights) {
  const SkinInput in{pos, nrm, joints, weights};
  Out o{std::vector<glm::vec3>(pos.size()), std::vector<glm::vec3>(nrm.size())};
  if (dqs) {
    std::vector<DqsJoint> dq(palette.size());
    dqs_joints(palette, dq);
    skin_dqs(palette, dq, in, o.p, o.n);
  } else {
    skin_lbs(palette, in, o.p, o.n);
  }
  return o;
}

void expect_near(glm::vec3 a, glm::vec3 b, float eps) {
  EXPECT_NEAR(a.x, b.x, eps);
  EXPECT_NEAR(a.y, b.y, eps);
  EXPECT_NEAR(a.z, b.z, eps);
}

const glm::mat4 kRz90 = glm::rotate(glm::mat4(1), glm::radians(90.0f), {0, 0, 1});

TEST(Skinning, LbsBlendsTranslationsByHand) {
  const std::array<glm::mat4, 2> palette = {glm::mat4(1), glm::translate(glm::mat4(1), {0, 2, 0})};
  const Out o = run(false, palette, {{1, 1, 1}}, {{0, 0, 1}}, {{0, 1, 0, 0}}, {{0.25f, 0.75f, 0, 0}});
  expect_near(o.p[0], {1, 2.5f, 1}, 1e-6f);  // + 0.75·2 in y
  expect_near(o.n[0], {0, 0, 1}, 1e-6f);
}

TEST(Skinning, HalfwayBetweenIdentityAndAQuarterTurnByHand) {
  const std::array<glm::mat4, 2> palette = {glm::mat4(1), kRz90};
  const std::vector<glm::vec4> w = {{0.5f, 0.5f, 0, 0}};
  // LBS: ½(1,0,0) + ½(0,1,0) = (½, ½, 0): the point moves inside the circle (the candy wrapper).
  const Out lbs = run(false, palette, {{1, 0, 0}}, {{1, 0, 0}}, {{0, 1, 0, 0}}, w);
  expect_near(lbs.p[0], {0.5f, 0.5f, 0}, 1e-6f);
  // DQS: the blend of two rotations about z is the 45° turn: (cos 45°, sin 45°, 0), on the circle.
  const Out dqs = run(true, palette, {{1, 0, 0}}, {{1, 0, 0}}, {{0, 1, 0, 0}}, w);
  expect_near(dqs.p[0], {0.70710678f, 0.70710678f, 0}, 1e-6f);
  expect_near(dqs.n[0], {0.70710678f, 0.70710678f, 0}, 1e-6f);
  expect_near(lbs.n[0], {0.70710678f, 0.70710678f, 0}, 1e-6f);  // renormalised
}

// The paper, independently, in double: q̂ᵢ = rᵢ + ε·½(tᵢ rᵢ) from each joint's own rotation quaternion
// (with its sign as given) and translation; b̂ = Σ wᵢ sᵢ q̂ᵢ with sᵢ = sign(r₀·rᵢ); c = b̂/‖b.real‖; then
// Algorithm 1's matrix: R(c₀) and t = 2·vec(c_ε c₀*), p' = R p + t.
struct DQ {
  double r[4], d[4];  // (x, y, z, w)
};
void qmul(const double a[4], const double b[4], double out[4]) {
  out[0] = a[3] * b[0] + b[3] * a[0] + a[1] * b[2] - a[2] * b[1];
  out[1] = a[3] * b[1] + b[3] * a[1] + a[2] * b[0] - a[0] * b[2];
  out[2] = a[3] * b[2] + b[3] * a[2] + a[0] * b[1] - a[1] * b[0];
  out[3] = a[3] * b[3] - a[0] * b[0] - a[1] * b[1] - a[2] * b[2];
}
glm::dvec3 paper_dqs(const std::array<math::Quat, 4>& rot, const std::array<glm::vec3, 4>& tr,
                     const glm::vec4& w, glm::vec3 p) {
  DQ b{};
  const double r0[4] = {rot[0].x, rot[0].y, rot[0].z, rot[0].w};
  for (int i = 0; i < 4; ++i) {
    const double r[4] = {rot[i].x, rot[i].y, rot[i].z, rot[i].w}, t[4] = {tr[i].x, tr[i].y, tr[i].z, 0};
    double d[4];
    qmul(t, r, d);
    const double dot = r0[0] * r[0] + r0[1] * r[1] + r0[2] * r[2] + r0[3] * r[3];
    const double s = (dot < 0 ? -1.0 : 1.0) * w[i];
    for (int k = 0; k < 4; ++k) b.r[k] += s * r[k], b.d[k] += s * 0.5 * d[k];
  }
  const double n = std::sqrt(b.r[0] * b.r[0] + b.r[1] * b.r[1] + b.r[2] * b.r[2] + b.r[3] * b.r[3]);
  for (int k = 0; k < 4; ++k) b.r[k] /= n, b.d[k] /= n;
  const double conj[4] = {-b.r[0], -b.r[1], -b.r[2], b.r[3]};
  double t[4];
  qmul(b.d, conj, t);
  const double x = b.r[0], y = b.r[1], z = b.r[2], ww = b.r[3];
  const glm::dmat3 R(1 - 2 * (y * y + z * z), 2 * (x * y + ww * z), 2 * (x * z - ww * y),  // column 0
                     2 * (x * y - ww * z), 1 - 2 * (x * x + z * z), 2 * (y * z + ww * x),  // column 1
                     2 * (x * z + ww * y), 2 * (y * z - ww * x), 1 - 2 * (x * x + y * y));
  return R * glm::dvec3(p) + 2.0 * glm::dvec3(t[0], t[1], t[2]);
}

TEST(Skinning, DqsIsThePapersFormula) {
  test::Rng rng(7);
  for (int n = 0; n < 2000; ++n) {
    std::array<math::Quat, 4> rot;
    std::array<glm::vec3, 4> tr;
    std::array<glm::mat4, 4> palette;
    for (int i = 0; i < 4; ++i) {
      rot[i] = rng.unit_quat();  // any sign: the matrix forgets it, the paper's sign rule must not care
      tr[i] = rng.vec();
      palette[i] = math::affine_transformation(glm::vec3(1), rot[i], tr[i]);
    }
    glm::vec4 w(rng.uniform(0, 1), rng.uniform(0, 1), rng.uniform(0, 1), rng.uniform(0, 1));
    w /= w.x + w.y + w.z + w.w;
    const glm::vec3 p = rng.vec();
    const Out o = run(true, palette, {p}, {}, {{0, 1, 2, 3}}, {w});
    const glm::dvec3 want = paper_dqs(rot, tr, w, p);
    // Near-antipodal blends amplify rounding by 1/‖b.real‖; the random weights keep that moderate.
    expect_near(o.p[0], glm::vec3(want), 2e-4f);
  }
}

TEST(Skinning, LbsAndDqsAgreeOnOneJoint) {
  test::Rng rng(11);
  double worst = 0;
  for (int n = 0; n < 2000; ++n) {
    // A unit-sized rig (as the twist tube's): joints and vertices within ±1.
    const glm::mat4 m = math::affine_transformation(glm::vec3(1), rng.unit_quat(), rng.vec() * 0.2f);
    const std::array<glm::mat4, 2> palette = {glm::mat4(1), m};
    const glm::vec3 p = rng.vec() * 0.2f;
    const Out a = run(false, palette, {p}, {}, {{1, 0, 0, 0}}, {{1, 0, 0, 0}});
    const Out b = run(true, palette, {p}, {}, {{1, 0, 0, 0}}, {{1, 0, 0, 0}});
    const glm::vec3 d = a.p[0] - b.p[0];
    const double scale = std::max(1.0f, glm::length(a.p[0]));
    worst = std::max(worst, std::max({std::fabs(d.x), std::fabs(d.y), std::fabs(d.z)}) / scale);
  }
  // Worst seen 4.2e-7 (3.5 float epsilons of max(1, |p'|)): the matrix → quaternion conversion and the
  // two formulas round differently; the bound leaves a little room.
  EXPECT_LT(worst, 6e-7) << worst;
}

TEST(Skinning, ScaledJointFallsBackToLbs) {
  const std::array<glm::mat4, 2> palette = {glm::scale(glm::mat4(1), {2, 2, 2}), kRz90};
  const std::vector<glm::vec3> p = {{1, 0, 0}, {1, 0, 0}};
  const std::vector<J> j = {{0, 1, 0, 0}, {1, 1, 0, 0}};
  const std::vector<glm::vec4> w = {{0.5f, 0.5f, 0, 0}, {1, 0, 0, 0}};
  const Out dqs = run(true, palette, p, {}, j, w), lbs = run(false, palette, p, {}, j, w);
  expect_near(dqs.p[0], lbs.p[0], 0);  // the scaled joint has weight: LBS, bit for bit
  expect_near(dqs.p[0], {1, 0.5f, 0}, 1e-6f);
  expect_near(dqs.p[1], {0, 1, 0}, 1e-6f);  // only the rigid joint weighs: DQS
}

}  // namespace
}  // namespace qs::anim
