// The interpolation lab's methods (compare.h). Everything between keys is computed in double: the
// angular speed is a finite difference over 2 ms, where float rotations (about 1e-7 off) would be
// several 1e-4 off in relative terms; a key itself is returned as the float matrix the product uses.
#include "anim/compare.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

namespace qs::anim {
namespace {

using glm::dmat3;

// A quaternion in double, (x, y, z, w) as math::Quat.
struct Qd {
  double x = 0, y = 0, z = 0, w = 1;
};
Qd add(Qd a, Qd b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z, a.w + b.w};
}
Qd mul(Qd a, double s) {
  return {a.x * s, a.y * s, a.z * s, a.w * s};
}
double dot(Qd a, Qd b) {
  return a.x * b.x + a.y * b.y + a.z * b.z + a.w * b.w;
}
Qd conj(Qd q) {
  return {-q.x, -q.y, -q.z, q.w};
}
// (u, a)(v, b) = (a·v + b·u + u×v, ab − u·v), as math::multiply.
Qd mul(Qd p, Qd q) {
  return {p.w * q.x + q.w * p.x + p.y * q.z - p.z * q.y, p.w * q.y + q.w * p.y + p.z * q.x - p.x * q.z,
          p.w * q.z + q.w * p.z + p.x * q.y - p.y * q.x, p.w * q.w - p.x * q.x - p.y * q.y - p.z * q.z};
}
Qd normalized(Qd q) {
  return mul(q, 1.0 / std::sqrt(dot(q, q)));
}
// Key i, normalized in double (a float key is unit only to about 1e-7, which matrix_of would keep).
Qd key(const QuatTrack& tr, std::size_t i) {
  const math::Quat q = tr.values[i];
  return normalized({q.x, q.y, q.z, q.w});
}
// log of a unit quaternion (sin θ·n, cos θ): the pure quaternion (θ·n, 0); math::log in double.
Qd log_unit(Qd q) {
  const double s = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z);
  if (s == 0.0) return {0, 0, 0, 0};
  const double k = std::atan2(s, q.w) / s;
  return {q.x * k, q.y * k, q.z * k, 0};
}
// exp of a pure quaternion (θ·n, 0): (sin θ·n, cos θ); math::exp in double.
Qd exp_pure(Qd v) {
  const double theta = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
  if (theta == 0.0) return {};
  const double k = std::sin(theta) / theta;
  return {v.x * k, v.y * k, v.z * k, std::cos(theta)};
}
// a·(a⁻¹b)^u: slerp along the arc from a to b as given (no shortest-arc flip; the caller flips).
Qd slerp_arc(Qd a, Qd b, double u) {
  const Qd l = log_unit(mul(conj(a), b));
  return mul(a, exp_pure(mul(l, u)));
}

// The rotation-and-scale matrix v ↦ q·v·q* of any quaternion (column vectors, as math::to_matrix for
// a unit one): the homogeneous form, so a non-unit q also scales by ‖q‖² (math::to_matrix's 1 − 2y² − 2z²
// form assumes ‖q‖ = 1).
dmat3 matrix_of(Qd q) {
  const double x = q.x, y = q.y, z = q.z, w = q.w;
  dmat3 m;  // m[c][r]: column c, row r
  m[0] = {w * w + x * x - y * y - z * z, 2 * (x * y + w * z), 2 * (x * z - w * y)};
  m[1] = {2 * (x * y - w * z), w * w - x * x + y * y - z * z, 2 * (y * z + w * x)};
  m[2] = {2 * (x * z + w * y), 2 * (y * z - w * x), w * w - x * x - y * y + z * z};
  return m;
}

// Euler angles of the lecture's XMQuaternionRotationRollPitchYaw order: roll about z first, then pitch
// about x, then yaw about y, i.e. M = Ry(yaw)·Rx(pitch)·Rz(roll) with column vectors, whose entries are
// M(1,2) = −sin p, M(0,2) = sin y cos p, M(2,2) = cos y cos p, M(1,0) = cos p sin r, M(1,1) = cos p cos r.
struct Euler {
  double yaw = 0, pitch = 0, roll = 0;
};
Euler euler_of(const dmat3& m) {
  const auto at = [&](int r, int c) { return m[c][r]; };
  Euler e;
  e.pitch = std::asin(std::clamp(-at(1, 2), -1.0, 1.0));
  if (std::hypot(at(1, 0), at(1, 1)) > 1e-12) {
    e.yaw = std::atan2(at(0, 2), at(2, 2));
    e.roll = std::atan2(at(1, 0), at(1, 1));
  } else {  // gimbal lock (pitch ±90°): only yaw ∓ roll is defined; put it all in yaw
    e.yaw = std::atan2(-at(2, 0), at(0, 0));
  }
  return e;
}
dmat3 matrix_of(const Euler& e) {
  const double cy = std::cos(e.yaw), sy = std::sin(e.yaw), cp = std::cos(e.pitch), sp = std::sin(e.pitch);
  const double cr = std::cos(e.roll), sr = std::sin(e.roll);
  dmat3 m;  // m[c][r]
  m[0] = {cy * cr + sy * sp * sr, cp * sr, -sy * cr + cy * sp * sr};
  m[1] = {-cy * sr + sy * sp * cr, cp * cr, sy * sr + cy * sp * cr};
  m[2] = {sy * cp, -sp, cy * cp};
  return m;
}
// a + u·(b − a) with b − a wrapped into [−π, π]: each angle the shorter way round.
double lerp_angle(double a, double b, double u) {
  double d = std::remainder(b - a, 2.0 * std::numbers::pi);
  return a + u * d;
}

// Shoemake's control point at key i of the rotation track: s_i = q_i·exp(−(d_i·log(q_i⁻¹q_{i−1}) +
// d_{i−1}·log(q_i⁻¹q_{i+1})) / (2(d_{i−1} + d_i))) with d the segments' durations (for equal ones this is
// the textbook −(log(q_i⁻¹q_{i+1}) + log(q_i⁻¹q_{i−1}))/4); neighbours are flipped into q_i's hemisphere.
// At the first and last key s = q. The same rule as math::squad_control, which the product's cubic uses.
Qd squad_control(const QuatTrack& tr, std::size_t i) {
  const Qd q = key(tr, i);
  if (i == 0 || i + 1 >= tr.size()) return q;
  Qd prev = key(tr, i - 1), next = key(tr, i + 1);
  if (dot(q, prev) < 0) prev = mul(prev, -1.0);
  if (dot(q, next) < 0) next = mul(next, -1.0);
  const double d0 = double(tr.times[i]) - tr.times[i - 1], d1 = double(tr.times[i + 1]) - tr.times[i];
  const Qd lp = log_unit(mul(conj(q), prev)), ln = log_unit(mul(conj(q), next));
  const Qd sum = add(mul(lp, d1), mul(ln, d0));
  return mul(q, exp_pure(mul(sum, -1.0 / (2.0 * (d0 + d1)))));
}

// squad(q0, q1, s0, s1, u) = slerp(slerp(q0, q1, u), slerp(s0, s1, u), 2u(1 − u)), every slerp along
// the arc as given; q1 and s1 are flipped into q0's hemisphere together.
Qd squad(const QuatTrack& tr, std::size_t i, double u) {
  const Qd q0 = key(tr, i), s0 = squad_control(tr, i);
  Qd q1 = key(tr, i + 1), s1 = squad_control(tr, i + 1);
  if (dot(q0, q1) < 0) {
    q1 = mul(q1, -1.0);
    s1 = mul(s1, -1.0);
  }
  return slerp_arc(slerp_arc(q0, q1, u), slerp_arc(s0, s1, u), 2.0 * u * (1.0 - u));
}

// The rotation by yaw about y, then pitch about x, then roll about z as a quaternion: q = q_y·q_x·q_z
// (M = Ry·Rx·Rz, so the roll is applied first).
Qd quat_of(const Euler& e) {
  const Qd y{0, std::sin(e.yaw / 2), 0, std::cos(e.yaw / 2)},
      x{std::sin(e.pitch / 2), 0, 0, std::cos(e.pitch / 2)};
  const Qd z{0, 0, std::sin(e.roll / 2), std::cos(e.roll / 2)};
  return mul(mul(y, x), z);
}

// The method's matrix inside segment i at u ∈ (0, 1) (non-rigid for lerp and matrix).
dmat3 between(const QuatTrack& tr, Method m, std::size_t i, double u) {
  const Qd q0 = key(tr, i);
  Qd q1 = key(tr, i + 1);
  if (dot(q0, q1) < 0) q1 = mul(q1, -1.0);  // the shorter arc, as the product's slerp
  const Qd lerp = add(mul(q0, 1.0 - u), mul(q1, u));
  switch (m) {
    case Method::Slerp:
      return matrix_of(slerp_arc(q0, q1, u));
    case Method::Nlerp:
      return matrix_of(normalized(lerp));
    case Method::Lerp:
      return matrix_of(lerp);
    case Method::Euler: {
      const Euler a = euler_of(matrix_of(q0)), b = euler_of(matrix_of(q1));
      return matrix_of(
          Euler{lerp_angle(a.yaw, b.yaw, u), lerp_angle(a.pitch, b.pitch, u), lerp_angle(a.roll, b.roll, u)});
    }
    case Method::Matrix:
      return matrix_of(q0) * (1.0 - u) + matrix_of(q1) * u;
    case Method::Squad:
      return matrix_of(squad(tr, i, u));
  }
  return matrix_of(q0);
}

// Where t falls in the rotation track: inside segment i at u ∈ (0, 1), or on the key that holds there
// (before the first key, after the last, at a key's time, in a step segment).
struct Where {
  bool inside = false;
  std::size_t index = 0;  // the segment when inside, else the key
  double u = 0;
};
Where locate(const QuatTrack& tr, double t) {
  if (!(t > tr.times.front())) return {false, 0, 0};  // also NaN
  if (t >= tr.times.back()) return {false, tr.size() - 1, 0};
  const std::size_t i =
      std::size_t(std::upper_bound(tr.times.begin(), tr.times.end(), t) - tr.times.begin()) - 1;
  const double u = (t - tr.times[i]) / (double(tr.times[i + 1]) - tr.times[i]);
  if (tr.interpolation[i] == Interpolation::Step || !(u > 0.0)) return {false, i, 0};
  return {true, i, u};
}

dmat3 key_matrix(const QuatTrack& tr, std::size_t i) {
  return dmat3(math::to_matrix(tr.values[i]));
}

// The nearest rotation (orthonormal polar factor) of m by Newton's iteration X ← (X + X⁻ᵀ)/2, which
// converges quadratically for any non-singular m. A (near-)singular m — matrix lerp halfway between
// two keys 180° apart — has no unique nearest rotation: `fallback` is returned then.
dmat3 nearest_rotation(dmat3 x, const dmat3& fallback) {
  for (int k = 0; k < 30; ++k) {
    if (!(std::fabs(glm::determinant(x)) > 1e-12)) return fallback;
    const dmat3 next = 0.5 * (x + glm::transpose(glm::inverse(x)));
    double change = 0;
    for (int c = 0; c < 3; ++c)
      for (int r = 0; r < 3; ++r) change = std::max(change, std::fabs(next[c][r] - x[c][r]));
    x = next;
    if (change < 1e-15) break;
  }
  return x;
}

// The method's rotation (its matrix's polar factor) in segment i at u ∈ [0, 1].
dmat3 rotation_in(const QuatTrack& tr, Method m, std::size_t i, double u) {
  if (!(u > 0.0)) return key_matrix(tr, i);
  const dmat3 r = between(tr, m, i, u);
  if (m != Method::Lerp && m != Method::Matrix) return r;
  return nearest_rotation(r, key_matrix(tr, u < 0.5 ? i : i + 1));
}

// The rotation angle of b·aᵀ, from its axial vector and trace (well conditioned for small angles).
double angle_between(const dmat3& a, const dmat3& b) {
  const dmat3 r = b * glm::transpose(a);
  const double sx = r[1][2] - r[2][1], sy = r[2][0] - r[0][2], sz = r[0][1] - r[1][0];
  return std::atan2(0.5 * std::sqrt(sx * sx + sy * sy + sz * sz), 0.5 * (r[0][0] + r[1][1] + r[2][2] - 1.0));
}

}  // namespace

const char* method_name(Method m) {
  switch (m) {
    case Method::Slerp:
      return "slerp";
    case Method::Nlerp:
      return "nlerp";
    case Method::Lerp:
      return "lerp";
    case Method::Euler:
      return "euler";
    case Method::Matrix:
      return "matrix";
    case Method::Squad:
      return "squad";
  }
  return "?";
}

std::optional<Method> parse_method(std::string_view name) {
  for (Method m : kAllMethods)
    if (name == method_name(m)) return m;
  return std::nullopt;
}

glm::mat3 rotation_with(const Clip& clip, Method m, float t) {
  const QuatTrack& tr = clip.tracks().rotation;
  if (tr.empty()) return glm::mat3(1.0f);
  const Where w = locate(tr, t);
  if (!w.inside) return math::to_matrix(tr.values[w.index]);  // a key exactly, as the product draws it
  return glm::mat3(between(tr, m, w.index, w.u));
}

math::Quat rotation_quat_with(const Clip& clip, Method m, float t) {
  const QuatTrack& tr = clip.tracks().rotation;
  if (tr.empty()) return math::identity();
  const Where w = locate(tr, t);
  if (!w.inside) return tr.values[w.index];
  const std::size_t i = w.index;
  const Qd q0 = key(tr, i);
  Qd q1 = key(tr, i + 1);
  if (dot(q0, q1) < 0) q1 = mul(q1, -1.0);
  Qd q;
  switch (m) {
    case Method::Slerp:
      q = slerp_arc(q0, q1, w.u);
      break;
    case Method::Nlerp:
    case Method::Lerp:
      q = normalized(add(mul(q0, 1.0 - w.u), mul(q1, w.u)));
      break;
    case Method::Euler: {
      const Euler a = euler_of(matrix_of(q0)), b = euler_of(matrix_of(q1));
      q = quat_of(Euler{lerp_angle(a.yaw, b.yaw, w.u), lerp_angle(a.pitch, b.pitch, w.u),
                        lerp_angle(a.roll, b.roll, w.u)});
      break;
    }
    case Method::Matrix: {
      const math::Quat f = math::from_matrix(glm::mat3(rotation_in(tr, m, i, w.u)));
      q = {f.x, f.y, f.z, f.w};
      break;
    }
    case Method::Squad:
      q = squad(tr, i, w.u);
      break;
  }
  if (dot(q, q0) < 0) q = mul(q, -1.0);
  q = normalized(q);
  return {float(q.x), float(q.y), float(q.z), float(q.w)};
}

glm::mat4 world_matrix_with(const Clip& clip, Method m, float t) {
  const Pose p = clip.sample(t);
  const glm::mat3 r = rotation_with(clip, m, t);
  return glm::mat4(glm::vec4(r[0] * p.scale.x, 0.0f), glm::vec4(r[1] * p.scale.y, 0.0f),
                   glm::vec4(r[2] * p.scale.z, 0.0f), glm::vec4(p.translation, 1.0f));
}

// Central differences over [t − h, t + h] clipped to the rotation segment that holds t, so that the
// window never spans a key: a step key's jump or a slerp key's kink never blends into the neighbour's
// speed, and at the clip's ends the difference is one-sided.
float angular_speed(const Clip& clip, Method m, float t) {
  constexpr double h = 1e-3;
  const QuatTrack& tr = clip.tracks().rotation;
  if (tr.size() < 2 || !std::isfinite(t)) return 0.0f;
  const double td = t;
  if (td < tr.times.front() || td > tr.times.back()) return 0.0f;
  const std::size_t i =
      std::min(std::size_t(std::upper_bound(tr.times.begin(), tr.times.end(), t) - tr.times.begin()) - 1,
               tr.size() - 2);
  if (tr.interpolation[i] == Interpolation::Step) return 0.0f;
  const double lo = std::max(td - h, double(tr.times[i])), hi = std::min(td + h, double(tr.times[i + 1]));
  const double w = hi - lo;
  if (!(w > 0.0)) return 0.0f;
  // Both ends in segment i: the key at hi is reached as u = 1, since the next segment may be step.
  const auto at = [&](double s) {
    return rotation_in(tr, m, i, (s - tr.times[i]) / (double(tr.times[i + 1]) - tr.times[i]));
  };
  const double speed = angle_between(at(lo), at(hi)) / w;
  return std::isfinite(speed) ? float(speed) : 0.0f;
}

glm::vec3 forward_axis(const Clip& clip, Method m, float t) {
  const QuatTrack& tr = clip.tracks().rotation;
  if (tr.empty()) return {0.0f, 0.0f, 1.0f};
  const Where w = locate(tr, t);
  const dmat3 r = w.inside ? rotation_in(tr, m, w.index, w.u) : key_matrix(tr, w.index);
  return glm::vec3(glm::normalize(r[2]));  // the image of +Z: column 2
}

}  // namespace qs::anim
