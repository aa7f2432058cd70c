// The overlay's rotation read-outs (app/core/quat_display.h). Every expected value is worked out by hand
// in the comment next to it: s = sin 45° = cos 45° = 1/√2.
#include <cmath>

#include <gtest/gtest.h>

#include "app/core/quat_display.h"

namespace {

using qs::app::KeyArc;
using qs::app::RollPitchYaw;
using qs::app::RotationDisplay;
using qs::math::Quat;

const float s = std::sqrt(0.5f);

TEST(KeyArc, NinetyDegreesAboutYFromTheIdentity) {
  // q = (0, s, 0, s): dot with the identity = s = cos 45°, Ω = 2·45° = 90°, no flip.
  const KeyArc a = qs::app::key_arc(Quat{}, Quat{0, s, 0, s});
  EXPECT_NEAR(a.degrees, 90.0f, 1e-3f);
  EXPECT_FALSE(a.flipped);
}

TEST(KeyArc, MinusQIsTheSameRotationReachedByAFlip) {
  // dot(q, −q) = −1: |dot| = 1, Ω = 0, the sign was negative.
  const KeyArc a = qs::app::key_arc(Quat{0, s, 0, s}, Quat{0, -s, 0, -s});
  EXPECT_NEAR(a.degrees, 0.0f, 1e-2f);
  EXPECT_TRUE(a.flipped);
}

TEST(KeyArc, TwoHundredSeventyDegreesIsWalkedAsNinety) {
  // 270° about y: (0, sin 135°, 0, cos 135°) = (0, s, 0, −s); dot with the identity = −s, so slerp
  // walks to −q (90° the other way): Ω = 90°, flipped.
  const KeyArc a = qs::app::key_arc(Quat{}, Quat{0, s, 0, -s});
  EXPECT_NEAR(a.degrees, 90.0f, 1e-3f);
  EXPECT_TRUE(a.flipped);
}

TEST(KeyArc, HalfTurnIsTheLongestArc) {
  // 180° about x: (1, 0, 0, 0), dot 0: Ω = 2·acos 0 = 180°, not flipped (the dot is not negative).
  const KeyArc a = qs::app::key_arc(Quat{}, Quat{1, 0, 0, 0});
  EXPECT_NEAR(a.degrees, 180.0f, 1e-3f);
  EXPECT_FALSE(a.flipped);
}

void expect_rpy(RollPitchYaw e, float roll, float pitch, float yaw) {
  EXPECT_NEAR(e.roll, roll, 1e-3f);
  EXPECT_NEAR(e.pitch, pitch, 1e-3f);
  EXPECT_NEAR(e.yaw, yaw, 1e-3f);
}

TEST(RollPitchYaw, SingleAxes) {
  expect_rpy(qs::app::roll_pitch_yaw(Quat{}), 0, 0, 0);
  expect_rpy(qs::app::roll_pitch_yaw(Quat{0, 0, s, s}), 90, 0, 0);  // 90° about z is roll
  expect_rpy(qs::app::roll_pitch_yaw(Quat{0, s, 0, s}), 0, 0, 90);  // 90° about y is yaw
  // 30° about x: (sin 15°, 0, 0, cos 15°) is pitch 30°.
  const float h = 15.0f * std::acos(-1.0f) / 180.0f;
  expect_rpy(qs::app::roll_pitch_yaw(Quat{std::sin(h), 0, 0, std::cos(h)}), 0, 30, 0);
}

TEST(RollPitchYaw, RollThenYaw) {
  // q_y(90°)·q_z(90°) = (0, s, 0, s)(0, 0, s, s): w = s² = ½, v = s(0, 0, s) + s(0, s, 0) +
  // (0, s, 0)×(0, 0, s) = (½, ½, ½): q = (½, ½, ½, ½), i.e. roll 90°, pitch 0, yaw 90°.
  expect_rpy(qs::app::roll_pitch_yaw(Quat{0.5f, 0.5f, 0.5f, 0.5f}), 90, 0, 90);
  const Quat q = qs::app::from_roll_pitch_yaw({90, 0, 90});
  EXPECT_NEAR(q.x, 0.5f, 1e-5f);
  EXPECT_NEAR(q.y, 0.5f, 1e-5f);
  EXPECT_NEAR(q.z, 0.5f, 1e-5f);
  EXPECT_NEAR(q.w, 0.5f, 1e-5f);
}

TEST(RollPitchYaw, GimbalLockPutsEverythingInYaw) {
  expect_rpy(qs::app::roll_pitch_yaw(Quat{s, 0, 0, s}), 0, 90, 0);  // 90° about x
  // q_y(90°)·q_x(90°) = (0, s, 0, s)(s, 0, 0, s): w = ½, v = (½, ½, 0) + (0, s, 0)×(s, 0, 0) =
  // (½, ½, −½): pitch 90°, and the yaw of 90° stays yaw.
  expect_rpy(qs::app::roll_pitch_yaw(Quat{0.5f, 0.5f, -0.5f, 0.5f}), 0, 90, 90);
}

TEST(AxisDegrees, OfTheEditorsQuaternion) {
  // (½, ½, ½, ½): cos(θ/2) = ½, θ = 120°; sin 60° = √3/2, so the axis is (½, ½, ½)/(√3/2) = (1, 1, 1)/√3.
  const qs::app::AxisDegrees a = qs::app::axis_degrees(Quat{0.5f, 0.5f, 0.5f, 0.5f});
  const float third = 1.0f / std::sqrt(3.0f);
  EXPECT_NEAR(a.degrees, 120.0f, 1e-3f);
  EXPECT_NEAR(a.axis.x, third, 1e-5f);
  EXPECT_NEAR(a.axis.y, third, 1e-5f);
  EXPECT_NEAR(a.axis.z, third, 1e-5f);
  // −q: the same rotation, written with w ≥ 0: the same row.
  const qs::app::AxisDegrees b = qs::app::axis_degrees(Quat{-0.5f, -0.5f, -0.5f, -0.5f});
  EXPECT_NEAR(b.degrees, 120.0f, 1e-3f);
  EXPECT_NEAR(b.axis.x, third, 1e-5f);
}

TEST(QuatText, FourDecimalsAndNoNegativeZero) {
  EXPECT_EQ(qs::app::quat_text(Quat{0, s, 0, s}), "q = (0.0000, 0.7071, 0.0000, 0.7071)");
  EXPECT_EQ(qs::app::quat_text(Quat{-0.0f, -0.00001f, -0.5f, 0.5f}), "q = (0.0000, 0.0000, -0.5000, 0.5000)");
}

TEST(QuatText, AxisAngleOfEitherSign) {
  EXPECT_EQ(qs::app::axis_angle_text(Quat{0, s, 0, s}), "axis (0.0000, 1.0000, 0.0000)  angle 90.0000 deg");
  // −q is the same rotation: shown as its w ≥ 0 representative.
  EXPECT_EQ(qs::app::axis_angle_text(Quat{0, -s, 0, -s}), "axis (0.0000, 1.0000, 0.0000)  angle 90.0000 deg");
}

TEST(Cells, QuaternionEulerAndArc) {
  const Quat q{0.5f, 0.5f, 0.5f, 0.5f};
  EXPECT_EQ(qs::app::rotation_cell(q, RotationDisplay::Quaternion), "0.5 0.5 0.5 0.5");
  EXPECT_EQ(qs::app::rotation_cell(q, RotationDisplay::Euler), "90 0 90");
  EXPECT_EQ(qs::app::arc_cell({90.0f, true}), "90 flip");
  EXPECT_EQ(qs::app::arc_cell({34.94f, false}), "34.9");
}

TEST(Display, CyclesThroughTheThreeForms) {
  RotationDisplay d = RotationDisplay::AxisAngle;
  d = qs::app::next_display(d);
  EXPECT_EQ(d, RotationDisplay::Quaternion);
  d = qs::app::next_display(d);
  EXPECT_EQ(d, RotationDisplay::Euler);
  EXPECT_EQ(qs::app::next_display(d), RotationDisplay::AxisAngle);
  EXPECT_STREQ(qs::app::display_name(RotationDisplay::Euler), "roll-pitch-yaw");
}

}  // namespace
