// LBS and DQS per vertex: the formulas of skinning.h, written as the shader will have them.
#include "anim/skinning.h"

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>

namespace qs::anim {
namespace {

// n / ‖n‖, or n itself when it has no length (a degenerate blend has no direction to keep).
glm::vec3 unit_or_same(glm::vec3 n) {
  const float len2 = glm::dot(n, n);
  return len2 > 0.0f ? n * (1.0f / std::sqrt(len2)) : n;
}

// M = Σᵢ wᵢ·palette[jᵢ].
glm::mat4 blended_matrix(std::span<const glm::mat4> palette, const std::array<std::uint16_t, 4>& j,
                         const glm::vec4& w) {
  return palette[j[0]] * w[0] + palette[j[1]] * w[1] + palette[j[2]] * w[2] + palette[j[3]] * w[3];
}

// The LBS of vertex v into the outputs.
void lbs_vertex(std::span<const glm::mat4> palette, const SkinInput& in, std::size_t v,
                std::span<glm::vec3> positions, std::span<glm::vec3> normals) {
  const glm::mat4 m = blended_matrix(palette, in.joints[v], in.weights[v]);
  positions[v] = glm::vec3(m * glm::vec4(in.positions[v], 1.0f));
  if (!in.normals.empty()) normals[v] = unit_or_same(glm::mat3(m) * in.normals[v]);
}

// b̂ = Σᵢ wᵢ sᵢ q̂ᵢ with sᵢ aligning each real part to the first influence's hemisphere, then b̂/‖b̂.real‖.
math::DualQuat blended_dq(std::span<const DqsJoint> dqs, const std::array<std::uint16_t, 4>& j,
                          const glm::vec4& w) {
  const math::DualQuat& q0 = dqs[j[0]].dq;
  math::DualQuat b{math::scale(q0.real, w[0]), math::scale(q0.dual, w[0])};
  for (int i = 1; i < 4; ++i) {
    const math::DualQuat& q = dqs[j[i]].dq;
    const float s = math::dot(q0.real, q.real) < 0.0f ? -w[i] : w[i];
    b.real = math::add(b.real, math::scale(q.real, s));
    b.dual = math::add(b.dual, math::scale(q.dual, s));
  }
  return math::dq_normalize(b);
}

bool any_scaled(std::span<const DqsJoint> dqs, const std::array<std::uint16_t, 4>& j, const glm::vec4& w) {
  for (int i = 0; i < 4; ++i)
    if (w[i] > 0.0f && !dqs[j[i]].rigid) return true;
  return false;
}

}  // namespace

void skin_lbs(std::span<const glm::mat4> palette, const SkinInput& in, std::span<glm::vec3> positions,
              std::span<glm::vec3> normals) {
  for (std::size_t v = 0; v < in.positions.size(); ++v) lbs_vertex(palette, in, v, positions, normals);
}

void dqs_joints(std::span<const glm::mat4> palette, std::span<DqsJoint> dqs) {
  for (std::size_t k = 0; k < palette.size(); ++k)
    dqs[k] = {math::dq_from_rigid_matrix(palette[k]), math::is_rigid(palette[k])};
}

void skin_dqs(std::span<const glm::mat4> palette, std::span<const DqsJoint> dqs, const SkinInput& in,
              std::span<glm::vec3> positions, std::span<glm::vec3> normals) {
  for (std::size_t v = 0; v < in.positions.size(); ++v) {
    const std::array<std::uint16_t, 4>& j = in.joints[v];
    const glm::vec4& w = in.weights[v];
    if (any_scaled(dqs, j, w)) {
      lbs_vertex(palette, in, v, positions, normals);
      continue;
    }
    const math::DualQuat c = blended_dq(dqs, j, w);
    positions[v] = math::dq_transform_point(c, in.positions[v]);
    if (!in.normals.empty()) normals[v] = math::dq_transform_vector(c, in.normals[v]);
  }
}

}  // namespace qs::anim
