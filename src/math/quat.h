// Quaternion algebra exactly as the lecture (ch. 22) teaches it, one named function per operation.
//
// Storage is (x, y, z, w) = (q1, q2, q3, q4): u = (x, y, z) is the imaginary vector part, w the real
// part — the lecture's and DirectXMath's order. (GLM's glm::quat *stores* x,y,z,w too but its
// constructor takes (w, x, y, z); convert with to_glm/from_glm, never by memcpy of a constructor list.)
//
// Vectors are glm::vec3. Matrices: the lecture writes row vectors, v' = v·Q. GLM uses column vectors,
// p' = M·p, so M = Qᵀ. Because GLM stores matrices column-major, the 3x3 array of the lecture's Q laid
// out row by row *is* GLM's column-major storage of M: to_matrix() returns that GLM matrix, and
// to_row_matrix() returns the lecture's Q as written (rows[i][j] = Q_ij) for teaching and tests.
#pragma once

#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

namespace qs::math {

struct Quat {
  float x = 0.0f, y = 0.0f, z = 0.0f, w = 1.0f;

  glm::vec3 vec() const { return {x, y, z}; }  // u, the imaginary vector part
};

// Lecture "Definition and Basic Operations": (u, a) = (v, b) iff u = v and a = b. Exact comparison.
bool equal(Quat p, Quat q);
// Component-wise |p_i − q_i| ≤ eps (for tests and tolerant comparisons).
bool near(Quat p, Quat q, float eps);
// Lecture: (u, a) ± (v, b) = (u ± v, a ± b).
inline Quat add(Quat p, Quat q) {
  return {p.x + q.x, p.y + q.y, p.z + q.z, p.w + q.w};
}
inline Quat sub(Quat p, Quat q) {
  return {p.x - q.x, p.y - q.y, p.z - q.z, p.w - q.w};
}
// Scalar multiplication sq = qs (commutative).
inline Quat scale(Quat q, float s) {
  return {q.x * s, q.y * s, q.z * s, q.w * s};
}
// A pure quaternion (v, 0) from a vector, and the real quaternion (0, 0, 0, s) from a scalar.
inline Quat pure(glm::vec3 v) {
  return {v.x, v.y, v.z, 0.0f};
}
inline Quat real(float s) {
  return {0.0f, 0.0f, 0.0f, s};
}

// Lecture product, cross-product form: (u, a)(v, b) = (a·v + b·u + u×v, ab − u·v).
Quat multiply(Quat p, Quat q);
// Lecture product, 4x4 matrix form: pq = L(p)·q with L(p) the lecture's matrix of p's components.
Quat multiply_matrix_form(Quat p, Quat q);
// The 4x4 matrix L(p) of the matrix form, rows[i][j] (row i, column j) exactly as the lecture prints it.
struct Mat4Rows {
  float rows[4][4];
};
Mat4Rows left_multiply_matrix(Quat p);

// Identity quaternion e = (0, 0, 0, 1): pe = ep = p.  (XMQuaternionIdentity)
inline Quat identity() {
  return {0.0f, 0.0f, 0.0f, 1.0f};
}
// Conjugate q* = (−u, w).  (XMQuaternionConjugate)
inline Quat conjugate(Quat q) {
  return {-q.x, -q.y, -q.z, q.w};
}
// Dot product p·q = u·v + st = ‖p‖‖q‖cos θ.  (XMQuaternionDot)
inline float dot(Quat p, Quat q) {
  return p.x * q.x + p.y * q.y + p.z * q.z + p.w * q.w;
}
// ‖q‖² = qq* = x² + y² + z² + w².
inline float norm_squared(Quat q) {
  return dot(q, q);
}
// Norm ‖q‖ = √(qq*).  (XMQuaternionLength)
float norm(Quat q);
// q / ‖q‖, treating q as a 4D vector. Throws std::domain_error for a zero or non-finite q.
// (XMQuaternionNormalize)
Quat normalize(Quat q);
// |‖q‖ − 1| ≤ tolerance.
bool is_unit(Quat q, float tolerance = 1e-5f);
// Inverse q⁻¹ = q*/‖q‖². Throws std::domain_error when q = 0 (zero has no inverse).
Quat inverse(Quat q);

// Polar representation of a unit quaternion: q = (sin θ·n, cos θ), θ ∈ [0, π], n a unit vector.
// For θ = 0 or π (u = 0) the axis is arbitrary; to_polar returns n = (1, 0, 0) then.
struct Polar {
  float theta = 0.0f;
  glm::vec3 n{1.0f, 0.0f, 0.0f};
};
Polar to_polar(Quat unit_q);
Quat from_polar(Polar p);

// Rotation operator R_q(v) = q·p·q* with p = (v, 0), evaluated literally as two quaternion products.
glm::vec3 rotate(Quat unit_q, glm::vec3 v);
// The same operator, expanded: (w² − u·u)v + 2(u·v)u + 2w(u×v).
glm::vec3 rotate_expanded(Quat unit_q, glm::vec3 v);

// Rotation quaternion q = (sin(θ/2)·n, cos(θ/2)) for a rotation by θ radians about `axis`. The axis is
// normalized first (like XMQuaternionRotationAxis). Throws std::domain_error for a zero or non-finite
// axis or a non-finite angle.
Quat from_axis_angle(glm::vec3 axis, float radians);
// Unit axis and angle in [0, π] of a unit quaternion, after choosing the w ≥ 0 representative of ±q.
// For the identity the axis is (1, 0, 0) and the angle 0.  (XMQuaternionToAxisAngle)
struct AxisAngle {
  glm::vec3 axis{1.0f, 0.0f, 0.0f};
  float radians = 0.0f;
};
AxisAngle to_axis_angle(Quat unit_q);

// Composition: R_q(R_p(v)) = R_qp(v), i.e. "first p, then q" is the product qp.
Quat compose(Quat first, Quat then);

// The lecture's 3x3 rotation matrix Q with v' = v·Q (row vectors), rows[i][j] = Q_ij.
struct Mat3Rows {
  float rows[3][3];
};
// Q with v' = v·Q:
//   | 1−2q2²−2q3²   2q1q2+2q3q4   2q1q3−2q2q4 |
//   | 2q1q2−2q3q4   1−2q1²−2q3²   2q2q3+2q1q4 |
//   | 2q1q3+2q2q4   2q2q3−2q1q4   1−2q1²−2q2² |
inline Mat3Rows to_row_matrix(Quat q) {
  const float x = q.x, y = q.y, z = q.z, w = q.w;
  return {{{1 - 2 * y * y - 2 * z * z, 2 * x * y + 2 * z * w, 2 * x * z - 2 * y * w},
           {2 * x * y - 2 * z * w, 1 - 2 * x * x - 2 * z * z, 2 * y * z + 2 * x * w},
           {2 * x * z + 2 * y * w, 2 * y * z - 2 * x * w, 1 - 2 * x * x - 2 * y * y}}};
}

// GLM (column vectors, p' = M·p) rotation matrix: M = Qᵀ.  (XMMatrixRotationQuaternion, transposed)
// GLM's m[c][r] is column c, row r. Storing m[i][j] = Q_ij makes M(r, c) = Q_cr, i.e. M = Qᵀ.
inline glm::mat3 to_matrix(Quat q) {
  const Mat3Rows Q = to_row_matrix(q);
  glm::mat3 m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m[i][j] = Q.rows[i][j];
  return m;
}

// Robust matrix → quaternion (Shepperd): computes the largest of 4w², 4x², 4y², 4z² from the trace and
// diagonal first and divides only by that one, so it is exact for the identity and 180° turns.
// Input: a GLM (column-vector) rotation matrix. Output has w ≥ 0.  (XMQuaternionRotationMatrix)
Quat from_matrix(const glm::mat3& m);
// The lecture's formula, kept as written for reference: q1 = √(R11 − R22 − R33 + 1)/2,
// q2 = (R12 + R21)/(4q1), q3 = (R13 + R31)/(4q1), q4 = (R23 − R32)/(4q1), with R the row-vector matrix.
// It divides by q1, so it breaks (non-finite or wrong) whenever x ≈ 0 — e.g. the identity. Do not use.
Quat from_row_matrix_lecture(const Mat3Rows& r);

// Spherical interpolation slerp(a, b, t) = (sin((1−t)θ)a + sin(tθ)b)/sin θ, θ = acos(a·b), along the
// shortest arc (b is negated when a·b < 0). Exact endpoints at t = 0 and 1; falls back to normalized
// lerp when the inputs are nearly parallel. Inputs must be unit quaternions.  (XMQuaternionSlerp)
Quat slerp(Quat a, Quat b, float t);

// The exponential map, as for complex numbers (e^{iθ} = cos θ + i sin θ): a unit quaternion is
// q = (sin θ·n, cos θ) = exp((θ·n, 0)). θ is half the rotation angle.
//
// log q = (θ·n, 0) for a unit q = (sin θ·n, cos θ), θ = atan2(‖u‖, w) ∈ [0, π]: a pure quaternion.
// log e = 0; for q = −e (u = 0, θ = π) the axis is arbitrary and log returns (π, 0, 0, 0), as to_polar.
// Input must be a unit quaternion (the real part ln‖q‖ of the general log is left out).
Quat log(Quat unit_q);
// exp((v, a)) = e^a·(sin‖v‖·v/‖v‖, cos‖v‖); exp((0, a)) = (0, e^a). For a pure quaternion (a = 0) the
// result is a unit quaternion: the rotation by 2‖v‖ about v.
Quat exp(Quat q);
// q^t = exp(t·log q) = (sin(tθ)·n, cos(tθ)) for a unit q = (sin θ·n, cos θ): the rotation by t times
// q's angle about q's axis. For w ≥ 0 this is slerp(identity(), q, t); for w < 0 it goes the long way
// round (q and −q are the same rotation, not the same path), where slerp takes −q.
Quat pow(Quat unit_q, float t);

// Spherical interpolation along the arc from a to b as given, without slerp's shortest-arc flip:
// a·(a⁻¹b)^t = a·pow(a*·b, t). Inputs must be unit quaternions.
Quat slerp_arc(Quat a, Quat b, float t);

// Shoemake's SQUAD ("spherical quadrangle"): a C¹ curve through unit keys q_i,
//   squad(q_i, q_i+1, s_i, s_i+1, u) = slerp_arc(slerp_arc(q_i, q_i+1, u), slerp_arc(s_i, s_i+1, u), 2u(1−u))
// with the control ("inner") quaternion of each key
//   s_i = q_i·exp(−(log(q_i⁻¹q_i+1) + log(q_i⁻¹q_i−1))/4)          (keys equally spaced in time)
//   s_i = q_i·exp(−(d_i·log(q_i⁻¹q_i−1) + d_i−1·log(q_i⁻¹q_i+1)) / (2(d_i−1 + d_i)))   (any spacing)
// where d_i−1 and d_i are the durations of the segments before and after key i. The weighted form is
// the one whose angular velocity is continuous at the key in time (not only in u): its tangent there is
// q_i·(log(q_i⁻¹q_i+1) − log(q_i⁻¹q_i−1))/(d_i−1 + d_i), Catmull-Rom's (p_i+1 − p_i−1)/(t_i+1 − t_i−1)
// in log space; for d_i−1 = d_i it is the textbook formula. `prev` and `next` are flipped into q's
// hemisphere first; q_i+1 and s_i+1 of a segment must be in q_i's (squad does not flip).
Quat squad_control(Quat prev, Quat q, Quat next, float d_prev = 1.0f, float d_next = 1.0f);
Quat squad(Quat q0, Quat q1, Quat s0, Quat s1, float u);

// Conversions to and from GLM (which stores x,y,z,w but constructs as (w, x, y, z)).
glm::quat to_glm(Quat q);
Quat from_glm(glm::quat q);

}  // namespace qs::math
