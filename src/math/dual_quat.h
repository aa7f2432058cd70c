// Unit dual quaternions for rigid motions (rotation + translation), as dual-quaternion skinning uses
// them (Kavan, Collins, Žára, O'Sullivan, "Skinning with Dual Quaternions", 2007). One named function
// per operation; the formulas are written out so the vertex shader can repeat them line for line.
//
// q̂ = r + ε·d with ε² = 0; r, d are math::Quat in (x, y, z, w) order. The rigid motion "rotate by the
// unit quaternion r, then translate by t" is q̂ = r + ε·½(t r), t the pure quaternion (t, 0). Unit:
// ‖r‖ = 1 and r·d = 0 (4D dot). Column-vector conventions like the rest of the project: multiply(a, b)
// applies b first, then a, like the matrix product A·B.
#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "math/quat.h"

namespace qs::math {

struct DualQuat {
  Quat real{};                        // r: the rotation
  Quat dual{0.0f, 0.0f, 0.0f, 0.0f};  // d = ½ t r: the translation
};

// The identity motion 1 + ε·0.
inline DualQuat dq_identity() {
  return {};
}

// q̂ = r + ε·½(t r): rotate by the unit quaternion `rotation`, then translate by `translation`.
DualQuat dq_from_rotation_translation(Quat rotation, glm::vec3 translation);

// The rigid motion of a column-vector matrix M = [R | t] (R a rotation: orthonormal, det +1; the
// bottom row is ignored). R's quaternion comes from math::from_matrix (w ≥ 0), t is column 3. A matrix
// with scale or shear gives the dual quaternion of from_matrix's reading of its 3x3 (not a rigid
// motion of M): check is_rigid first.
DualQuat dq_from_rigid_matrix(const glm::mat4& m);

// True when M's 3x3 is a rotation within `tolerance`: columns of unit length, mutually orthogonal, det
// > 0 (no reflection, no scale, no shear).
bool is_rigid(const glm::mat4& m, float tolerance = 1e-4f);

// The translation t = 2·vec(d r*) of a unit dual quaternion.
glm::vec3 dq_translation(const DualQuat& q);

// The column-vector matrix [R(r) | t] of a unit dual quaternion.
glm::mat4 dq_to_matrix(const DualQuat& q);

// â·b̂ = a.r·b.r + ε·(a.r·b.d + a.d·b.r): the motion "b, then a" (matrix A·B). Unit in, unit out (up
// to rounding).
DualQuat dq_multiply(const DualQuat& a, const DualQuat& b);

// Conjugate (r*, d*): for a unit q̂ the inverse motion.
inline DualQuat dq_conjugate(const DualQuat& q) {
  return {conjugate(q.real), conjugate(q.dual)};
}

// q̂ / ‖r‖: both parts divided by the real part's norm, as the paper's DLB does after blending (the
// dual part is not re-orthogonalised; for a blend of unit dual quaternions the result is the paper's
// rigid motion). The real part must be non-zero (a blend of sign-aligned unit quaternions with
// non-negative weights summing to 1 always is).
DualQuat dq_normalize(const DualQuat& q);

// Point p moved by a unit q̂ = r + ε·d (r = (r⃗, r₀), d = (d⃗, d₀)):
//   p' = p + 2 r⃗ × (r⃗ × p + r₀ p) + 2 (r₀ d⃗ − d₀ r⃗ + r⃗ × d⃗)
glm::vec3 dq_transform_point(const DualQuat& q, glm::vec3 p);

// Direction v rotated by q̂'s rotation only: v' = v + 2 r⃗ × (r⃗ × v + r₀ v).
glm::vec3 dq_transform_vector(const DualQuat& q, glm::vec3 v);

}  // namespace qs::math
