// Unit dual quaternions: the formulas of dual_quat.h, each written out once.
#include "math/dual_quat.h"

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>

namespace qs::math {

DualQuat dq_from_rotation_translation(Quat rotation, glm::vec3 translation) {
  return {rotation, scale(multiply(pure(translation), rotation), 0.5f)};
}

DualQuat dq_from_rigid_matrix(const glm::mat4& m) {
  return dq_from_rotation_translation(from_matrix(glm::mat3(m)), glm::vec3(m[3]));
}

bool is_rigid(const glm::mat4& m, float tolerance) {
  const glm::vec3 c0(m[0]), c1(m[1]), c2(m[2]);
  const auto unit = [&](glm::vec3 c) { return std::fabs(glm::dot(c, c) - 1.0f) <= 2.0f * tolerance; };
  const auto orthogonal = [&](glm::vec3 a, glm::vec3 b) { return std::fabs(glm::dot(a, b)) <= tolerance; };
  return unit(c0) && unit(c1) && unit(c2) && orthogonal(c0, c1) && orthogonal(c0, c2) && orthogonal(c1, c2) &&
         glm::dot(glm::cross(c0, c1), c2) > 0.0f;
}

glm::vec3 dq_translation(const DualQuat& q) {
  return 2.0f * multiply(q.dual, conjugate(q.real)).vec();
}

glm::mat4 dq_to_matrix(const DualQuat& q) {
  glm::mat4 m(to_matrix(q.real));
  m[3] = glm::vec4(dq_translation(q), 1.0f);
  return m;
}

DualQuat dq_multiply(const DualQuat& a, const DualQuat& b) {
  return {multiply(a.real, b.real), add(multiply(a.real, b.dual), multiply(a.dual, b.real))};
}

DualQuat dq_normalize(const DualQuat& q) {
  const float inv = 1.0f / std::sqrt(norm_squared(q.real));
  return {scale(q.real, inv), scale(q.dual, inv)};
}

glm::vec3 dq_transform_point(const DualQuat& q, glm::vec3 p) {
  const glm::vec3 r = q.real.vec(), d = q.dual.vec();
  const float r0 = q.real.w, d0 = q.dual.w;
  return p + 2.0f * glm::cross(r, glm::cross(r, p) + r0 * p) + 2.0f * (r0 * d - d0 * r + glm::cross(r, d));
}

glm::vec3 dq_transform_vector(const DualQuat& q, glm::vec3 v) {
  const glm::vec3 r = q.real.vec();
  return v + 2.0f * glm::cross(r, glm::cross(r, v) + q.real.w * v);
}

}  // namespace qs::math
