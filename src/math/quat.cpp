#include "math/quat.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <glm/geometric.hpp>

namespace qs::math {

bool equal(Quat p, Quat q) {
  return p.x == q.x && p.y == q.y && p.z == q.z && p.w == q.w;
}

bool near(Quat p, Quat q, float eps) {
  return std::fabs(p.x - q.x) <= eps && std::fabs(p.y - q.y) <= eps && std::fabs(p.z - q.z) <= eps &&
         std::fabs(p.w - q.w) <= eps;
}

// (u, a)(v, b) = (a·v + b·u + u×v, ab − u·v)
Quat multiply(Quat p, Quat q) {
  const glm::vec3 u = p.vec(), v = q.vec();
  const float a = p.w, b = q.w;
  const glm::vec3 r = a * v + b * u + glm::cross(u, v);
  return {r.x, r.y, r.z, a * b - glm::dot(u, v)};
}

// The lecture's L(p):
//   | p4 −p3  p2  p1 |
//   | p3  p4 −p1  p2 |
//   |−p2  p1  p4  p3 |
//   |−p1 −p2 −p3  p4 |
Mat4Rows left_multiply_matrix(Quat p) {
  return {{{p.w, -p.z, p.y, p.x}, {p.z, p.w, -p.x, p.y}, {-p.y, p.x, p.w, p.z}, {-p.x, -p.y, -p.z, p.w}}};
}

// pq = L(p)·(q1, q2, q3, q4)ᵀ
Quat multiply_matrix_form(Quat p, Quat q) {
  const Mat4Rows L = left_multiply_matrix(p);
  const float qv[4] = {q.x, q.y, q.z, q.w};
  float r[4];
  for (int i = 0; i < 4; ++i)
    r[i] = L.rows[i][0] * qv[0] + L.rows[i][1] * qv[1] + L.rows[i][2] * qv[2] + L.rows[i][3] * qv[3];
  return {r[0], r[1], r[2], r[3]};
}

float norm(Quat q) {
  return std::sqrt(norm_squared(q));
}

Quat normalize(Quat q) {
  const float n = norm(q);
  if (!(n > 0.0f) || !std::isfinite(n))
    throw std::domain_error("normalize: quaternion is zero or not finite");
  return scale(q, 1.0f / n);
}

bool is_unit(Quat q, float tolerance) {
  return std::fabs(norm(q) - 1.0f) <= tolerance;
}

// q⁻¹ = q*/‖q‖²
Quat inverse(Quat q) {
  const float n2 = norm_squared(q);
  if (!(n2 > 0.0f) || !std::isfinite(n2))
    throw std::domain_error("inverse: the zero quaternion has no inverse");
  return scale(conjugate(q), 1.0f / n2);
}

// q = (sin θ·n, cos θ), θ ∈ [0, π]
Polar to_polar(Quat q) {
  const float s = glm::length(q.vec());
  Polar p;
  p.theta = std::atan2(s, q.w);  // in [0, π] because s ≥ 0; better conditioned than acos(w) near 0 and π
  if (s > 0.0f) p.n = q.vec() / s;
  return p;
}

Quat from_polar(Polar p) {
  const glm::vec3 u = std::sin(p.theta) * p.n;
  return {u.x, u.y, u.z, std::cos(p.theta)};
}

// R_q(v) = q·p·q*, p = (v, 0)
glm::vec3 rotate(Quat q, glm::vec3 v) {
  return multiply(multiply(q, pure(v)), conjugate(q)).vec();
}

// (w² − u·u)v + 2(u·v)u + 2w(u×v)
glm::vec3 rotate_expanded(Quat q, glm::vec3 v) {
  const glm::vec3 u = q.vec();
  const float w = q.w;
  return (w * w - glm::dot(u, u)) * v + 2.0f * glm::dot(u, v) * u + 2.0f * w * glm::cross(u, v);
}

// q = (sin(θ/2)·n, cos(θ/2)), n = axis/‖axis‖
Quat from_axis_angle(glm::vec3 axis, float radians) {
  const float len = glm::length(axis);
  if (!std::isfinite(len) || !(len > 0.0f))
    throw std::domain_error("from_axis_angle: the axis must be a non-zero finite vector");
  if (!std::isfinite(radians)) throw std::domain_error("from_axis_angle: the angle must be finite");
  const glm::vec3 n = axis / len;
  const float h = 0.5f * radians;
  const glm::vec3 u = std::sin(h) * n;
  return {u.x, u.y, u.z, std::cos(h)};
}

AxisAngle to_axis_angle(Quat q) {
  if (q.w < 0.0f) q = scale(q, -1.0f);  // q and −q are the same rotation; pick w ≥ 0 so angle ∈ [0, π]
  const Polar p = to_polar(q);          // q = (sin(θ/2)n, cos(θ/2)) with θ/2 ∈ [0, π/2]
  return {p.n, 2.0f * p.theta};
}

// R_q(R_p(v)) = (qp)v(qp)⁻¹
Quat compose(Quat first, Quat then) {
  return multiply(then, first);
}

// Shepperd's method on the column-vector matrix M (M(r, c) = m[c][r]).
Quat from_matrix(const glm::mat3& m) {
  const float m00 = m[0][0], m11 = m[1][1], m22 = m[2][2];
  const float trace = m00 + m11 + m22;
  // 4w² = 1 + tr, 4x² = 1 + m00 − m11 − m22, ... ; divide only by the largest of them.
  Quat q;
  if (trace >= m00 && trace >= m11 && trace >= m22) {
    const float s = 2.0f * std::sqrt(std::max(0.0f, 1.0f + trace));  // s = 4w
    q = {(m[1][2] - m[2][1]) / s, (m[2][0] - m[0][2]) / s, (m[0][1] - m[1][0]) / s, 0.25f * s};
  } else if (m00 >= m11 && m00 >= m22) {
    const float s = 2.0f * std::sqrt(std::max(0.0f, 1.0f + m00 - m11 - m22));  // s = 4x
    q = {0.25f * s, (m[1][0] + m[0][1]) / s, (m[2][0] + m[0][2]) / s, (m[1][2] - m[2][1]) / s};
  } else if (m11 >= m22) {
    const float s = 2.0f * std::sqrt(std::max(0.0f, 1.0f + m11 - m00 - m22));  // s = 4y
    q = {(m[1][0] + m[0][1]) / s, 0.25f * s, (m[2][1] + m[1][2]) / s, (m[2][0] - m[0][2]) / s};
  } else {
    const float s = 2.0f * std::sqrt(std::max(0.0f, 1.0f + m22 - m00 - m11));  // s = 4z
    q = {(m[2][0] + m[0][2]) / s, (m[2][1] + m[1][2]) / s, 0.25f * s, (m[0][1] - m[1][0]) / s};
  }
  if (q.w < 0.0f) q = scale(q, -1.0f);
  return normalize(q);
}

// As printed in the lecture (1-based R_ij = r.rows[i-1][j-1]).
Quat from_row_matrix_lecture(const Mat3Rows& r) {
  const float R11 = r.rows[0][0], R12 = r.rows[0][1], R13 = r.rows[0][2];
  const float R21 = r.rows[1][0], R22 = r.rows[1][1], R23 = r.rows[1][2];
  const float R31 = r.rows[2][0], R32 = r.rows[2][1], R33 = r.rows[2][2];
  const float q1 = std::sqrt(R11 - R22 - R33 + 1.0f) / 2.0f;
  return {q1, (R12 + R21) / (4.0f * q1), (R13 + R31) / (4.0f * q1), (R23 - R32) / (4.0f * q1)};
}

// slerp(a, b, t) = (sin((1−t)θ)a + sin(tθ)b)/sin θ, θ = acos(a·b)
Quat slerp(Quat a, Quat b, float t) {
  if (t == 0.0f) return a;
  float d = dot(a, b);
  if (d < 0.0f) {  // shortest path: −b is the same rotation as b and closer to a
    b = scale(b, -1.0f);
    d = -d;
  }
  if (t == 1.0f) return b;
  // sin θ = ‖b − (a·b)a‖ and θ = atan2(sin θ, cos θ) keep full relative precision for small θ, where
  // acos(a·b) loses it (acos has infinite slope at 1).
  const Quat perp = sub(b, scale(a, d));
  const float sin_theta = norm(perp);
  // Nearly parallel (θ < 1e-3): slerp and nlerp differ by < θ³/20 ≈ 5e-11 rad, and 1/sin θ would
  // amplify rounding; use normalized lerp.
  constexpr float kNlerpBelowSinTheta = 1e-3f;
  if (sin_theta < kNlerpBelowSinTheta) return normalize(add(a, scale(sub(b, a), t)));
  const float theta = std::atan2(sin_theta, d);
  const float c1 = std::sin((1.0f - t) * theta) / sin_theta;
  const float c2 = std::sin(t * theta) / sin_theta;
  return normalize(add(scale(a, c1), scale(b, c2)));
}

// log q = (θ·n, 0), θ = atan2(‖u‖, w), n = u/‖u‖
Quat log(Quat q) {
  const float s = std::hypot(q.x, q.y, q.z);  // sin θ; hypot: no underflow of tiny angles' squares
  if (s == 0.0f) return {q.w >= 0.0f ? 0.0f : std::numbers::pi_v<float>, 0.0f, 0.0f, 0.0f};  // e, −e
  const float k = std::atan2(s, q.w) / s;  // θ/sin θ, finite also for tiny angles
  return {q.x * k, q.y * k, q.z * k, 0.0f};
}

// exp((v, a)) = e^a·(sin‖v‖·v/‖v‖, cos‖v‖)
Quat exp(Quat q) {
  const float theta = std::hypot(q.x, q.y, q.z);
  const float ea = std::exp(q.w);
  if (theta == 0.0f) return {0.0f, 0.0f, 0.0f, ea};
  const float k = ea * std::sin(theta) / theta;
  return {q.x * k, q.y * k, q.z * k, ea * std::cos(theta)};
}

// q^t = exp(t·log q)
Quat pow(Quat q, float t) {
  return exp(scale(log(q), t));
}

// a·(a*b)^t
Quat slerp_arc(Quat a, Quat b, float t) {
  return multiply(a, pow(multiply(conjugate(a), b), t));
}

// s = q·exp(−(d_next·log(q*·prev) + d_prev·log(q*·next)) / (2(d_prev + d_next)))
Quat squad_control(Quat prev, Quat q, Quat next, float d_prev, float d_next) {
  if (dot(q, prev) < 0.0f) prev = scale(prev, -1.0f);
  if (dot(q, next) < 0.0f) next = scale(next, -1.0f);
  const Quat to_prev = log(multiply(conjugate(q), prev)), to_next = log(multiply(conjugate(q), next));
  const Quat sum = add(scale(to_prev, d_next), scale(to_next, d_prev));
  return multiply(q, exp(scale(sum, -1.0f / (2.0f * (d_prev + d_next)))));
}

// squad = slerp_arc(slerp_arc(q0, q1, u), slerp_arc(s0, s1, u), 2u(1−u))
Quat squad(Quat q0, Quat q1, Quat s0, Quat s1, float u) {
  return slerp_arc(slerp_arc(q0, q1, u), slerp_arc(s0, s1, u), 2.0f * u * (1.0f - u));
}

glm::quat to_glm(Quat q) {
  return glm::quat(q.w, q.x, q.y, q.z);
}
Quat from_glm(glm::quat q) {
  return {q.x, q.y, q.z, q.w};
}

}  // namespace qs::math
