// The overlay's rotation read-outs (issue 21): the live quaternion with its axis and angle, the arc
// slerp walks between consecutive keys (and whether it took the short way by negating a key), and the
// three ways the keyframe table shows a rotation (axis + degrees, quaternion, roll-pitch-yaw). Pure
// math and text, no ImGui: the panels only print these strings.
#pragma once

#include <string>

#include <glm/vec3.hpp>

#include "math/quat.h"

namespace qs::app {

// How the keyframe table and editor show a key's rotation (a click on the rotation header cycles).
enum class RotationDisplay : unsigned char { AxisAngle, Quaternion, Euler };
RotationDisplay next_display(RotationDisplay d);
const char* display_name(RotationDisplay d);  // "axis + degrees", "quaternion", "roll-pitch-yaw"

// The arc slerp walks from key a to key b: Ω = 2·acos(|a·b|) in degrees, in [0, 180]. `flipped` when
// a·b < 0: the segment interpolates towards −b, the short way (anim::Clip::Slerp's sign).
struct KeyArc {
  float degrees = 0.0f;
  bool flipped = false;
};
KeyArc key_arc(math::Quat a, math::Quat b);

// Roll, pitch, yaw in degrees in the book's order (XMQuaternionRotationRollPitchYaw): roll about z
// first, then pitch about x, then yaw about y, i.e. q = q_y(yaw)·q_x(pitch)·q_z(roll). At pitch ±90°
// (gimbal lock) only yaw ∓ roll is defined: roll is 0 and the rest is in yaw.
struct RollPitchYaw {
  float roll = 0.0f, pitch = 0.0f, yaw = 0.0f;
};
RollPitchYaw roll_pitch_yaw(math::Quat unit_q);
math::Quat from_roll_pitch_yaw(RollPitchYaw degrees);

// What the editor writes into a key's row after an edit as a quaternion or roll-pitch-yaw: the rotation
// as axis + degrees (the table's and the file's form), of the w ≥ 0 representative (math::to_axis_angle:
// degrees in [0, 180]; the identity's axis is (1, 0, 0)).
struct AxisDegrees {
  glm::vec3 axis{1.0f, 0.0f, 0.0f};
  float degrees = 0.0f;
};
AxisDegrees axis_degrees(math::Quat unit_q);

// "q = (x, y, z, w)" with 4 decimals.
std::string quat_text(math::Quat q);
// "axis (x, y, z)  angle A deg" with 4 decimals, of the w ≥ 0 representative (math::to_axis_angle).
std::string axis_angle_text(math::Quat unit_q);
// A table cell: "x y z w" for Quaternion, "r p y" for Euler (3 significant digits, like the other cells).
std::string rotation_cell(math::Quat unit_q, RotationDisplay d);
// The Ω cell: "90" or "90 flip" (3 significant digits).
std::string arc_cell(KeyArc arc);

}  // namespace qs::app
