#include "app/core/quat_display.h"

#include <cmath>
#include <cstdio>
#include <numbers>

namespace qs::app {

namespace {

constexpr float kDeg = 180.0f / std::numbers::pi_v<float>;
constexpr double kDegD = 180.0 / std::numbers::pi;

// printf into a std::string (GCC 12 has no std::format).
template <typename... Args>
std::string text(const char* fmt, Args... args) {
  char buf[128];
  std::snprintf(buf, sizeof buf, fmt, args...);
  return buf;
}

// −0.0000 prints as 0.0000: a sign that only rounding made is noise on screen.
double tidy(float v) {
  return std::fabs(v) < 5e-5f ? 0.0 : static_cast<double>(v);
}

}  // namespace

RotationDisplay next_display(RotationDisplay d) {
  switch (d) {
    case RotationDisplay::AxisAngle:
      return RotationDisplay::Quaternion;
    case RotationDisplay::Quaternion:
      return RotationDisplay::Euler;
    case RotationDisplay::Euler:
      break;
  }
  return RotationDisplay::AxisAngle;
}

const char* display_name(RotationDisplay d) {
  switch (d) {
    case RotationDisplay::AxisAngle:
      return "axis + degrees";
    case RotationDisplay::Quaternion:
      return "quaternion";
    case RotationDisplay::Euler:
      break;
  }
  return "roll-pitch-yaw";
}

KeyArc key_arc(math::Quat a, math::Quat b) {
  const bool flip = math::dot(a, b) < 0.0f;
  const double sign = flip ? -1.0 : 1.0;
  // acos(|a·b|) loses half the digits near |a·b| = 1 (a key and a nearly equal one); the angle φ between
  // a and ±b is 2·atan2(|a ∓ b|, |a ± b|) at full precision, and Ω = 2φ.
  double diff = 0, sum = 0;
  const float ca[4] = {a.x, a.y, a.z, a.w}, cb[4] = {b.x, b.y, b.z, b.w};
  for (int i = 0; i < 4; ++i) {
    diff += (ca[i] - sign * cb[i]) * (ca[i] - sign * cb[i]);
    sum += (ca[i] + sign * cb[i]) * (ca[i] + sign * cb[i]);
  }
  return {static_cast<float>(4.0 * std::atan2(std::sqrt(diff), std::sqrt(sum)) * kDegD), flip};
}

RollPitchYaw roll_pitch_yaw(math::Quat q) {
  const double x = q.x, y = q.y, z = q.z, w = q.w;
  // Entries of M = Ry·Rx·Rz (column vectors) written in q's components: M(1,2) = −sin p,
  // M(1,0) = cos p sin r, M(1,1) = cos p cos r, M(0,2) / M(2,2) = tan y. Pitch from atan2 of sin p and
  // cos p = |(M(1,0), M(1,1))|: asin alone is imprecise near ±90°.
  const double m12 = 2 * (y * z - w * x), m10 = 2 * (x * y + w * z), m11 = 1 - 2 * (x * x + z * z);
  const double cos_p = std::hypot(m10, m11);
  RollPitchYaw e;
  e.pitch = static_cast<float>(std::atan2(-m12, cos_p) * kDegD);
  double yaw = 0, roll = 0;
  if (cos_p > 1e-5) {
    yaw = std::atan2(2 * (x * z + w * y), 1 - 2 * (x * x + y * y));
    roll = std::atan2(m10, m11);
  } else {  // gimbal lock: M(2,0) / M(0,0) = −tan(yaw ∓ roll)
    yaw = std::atan2(-2 * (x * z - w * y), 1 - 2 * (y * y + z * z));
  }
  e.yaw = static_cast<float>(yaw * kDegD);
  e.roll = static_cast<float>(roll * kDegD);
  return e;
}

math::Quat from_roll_pitch_yaw(RollPitchYaw e) {
  const math::Quat roll = math::from_axis_angle({0, 0, 1}, e.roll / kDeg);
  const math::Quat pitch = math::from_axis_angle({1, 0, 0}, e.pitch / kDeg);
  const math::Quat yaw = math::from_axis_angle({0, 1, 0}, e.yaw / kDeg);
  return math::compose(math::compose(roll, pitch), yaw);
}

AxisDegrees axis_degrees(math::Quat unit_q) {
  const math::AxisAngle a = math::to_axis_angle(unit_q);
  return {a.axis, a.radians * kDeg};
}

std::string quat_text(math::Quat q) {
  return text("q = (%.4f, %.4f, %.4f, %.4f)", tidy(q.x), tidy(q.y), tidy(q.z), tidy(q.w));
}

std::string axis_angle_text(math::Quat unit_q) {
  const math::AxisAngle a = math::to_axis_angle(unit_q);
  return text("axis (%.4f, %.4f, %.4f)  angle %.4f deg", tidy(a.axis.x), tidy(a.axis.y), tidy(a.axis.z),
              tidy(a.radians * kDeg));
}

std::string rotation_cell(math::Quat q, RotationDisplay d) {
  if (d == RotationDisplay::Euler) {
    const RollPitchYaw e = roll_pitch_yaw(q);
    return text("%.3g %.3g %.3g", tidy(e.roll), tidy(e.pitch), tidy(e.yaw));
  }
  return text("%.3g %.3g %.3g %.3g", tidy(q.x), tidy(q.y), tidy(q.z), tidy(q.w));
}

std::string arc_cell(KeyArc arc) {
  return arc.flipped ? text("%.3g flip", tidy(arc.degrees)) : text("%.3g", tidy(arc.degrees));
}

}  // namespace qs::app
