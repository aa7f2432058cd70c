// CPU skinning of a mesh's positions and normals by a skin palette (anim::skin_palette): linear blend
// skinning (LBS) and dual-quaternion skinning (DQS; Kavan, Collins, Žára, O'Sullivan 2007). The vertex
// shader repeats the same formulas (docs/skinning.md). Up to four influences per vertex; joint indices
// index the palette, weights are ≥ 0 and sum to 1 (the loaders guarantee both).
#pragma once

#include <array>
#include <cstdint>
#include <span>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "math/dual_quat.h"

namespace qs::anim {

// The bind-pose vertices and their influences, all the same count (normals may be empty).
struct SkinInput {
  std::span<const glm::vec3> positions;
  std::span<const glm::vec3> normals;  // empty: no normals to skin
  std::span<const std::array<std::uint16_t, 4>> joints;
  std::span<const glm::vec4> weights;
};

// LBS: with M = Σᵢ wᵢ·palette[jᵢ] (the blended matrix), p' = M·(p, 1) and n' = normalize(M₃ₓ₃·n).
// (The normal's M₃ₓ₃ rather than its inverse transpose is exact for rotations and uniform scale, as
// GPU skinning commonly does.) positions: in.positions.size(); normals: in.normals.size() (empty when
// in.normals is). Every joint index < palette.size().
void skin_lbs(std::span<const glm::mat4> palette, const SkinInput& in, std::span<glm::vec3> positions,
              std::span<glm::vec3> normals);

// One palette matrix ready for DQS: its unit dual quaternion and whether it is rigid (math::is_rigid).
struct DqsJoint {
  math::DualQuat dq;
  bool rigid = true;
};

// dqs[k] = {dq_from_rigid_matrix(palette[k]), is_rigid(palette[k])}: once per palette, before
// skin_dqs. dqs: palette.size().
void dqs_joints(std::span<const glm::mat4> palette, std::span<DqsJoint> dqs);

// DQS, the paper's DLB: with q̂ᵢ = dqs[jᵢ].dq, sᵢ = sign(q̂₀.real · q̂ᵢ.real) (+1 for 0: the first
// influence's hemisphere), b̂ = Σᵢ wᵢ sᵢ q̂ᵢ and ĉ = b̂ / ‖b̂.real‖:
//   p' = dq_transform_point(ĉ, p), n' = dq_transform_vector(ĉ, n) (unit in, unit out).
// Scale fallback: a vertex with any weighted influence (wᵢ > 0) on a non-rigid joint (scale, shear or a
// reflection in its palette matrix, which no dual quaternion holds) is skinned by LBS exactly as
// skin_lbs does, so scaled joints deform as LBS and every other vertex keeps DQS's volume. Keep a
// model's placement scale out of the palette (apply it after skinning) so it does not trigger this.
// Sizes as skin_lbs; dqs: dqs_joints(palette).
void skin_dqs(std::span<const glm::mat4> palette, std::span<const DqsJoint> dqs, const SkinInput& in,
              std::span<glm::vec3> positions, std::span<glm::vec3> normals);

}  // namespace qs::anim
