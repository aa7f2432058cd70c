// CameraController: the book's start pose, speeds and turn rates, with expected values worked out by
// hand from Luna's Camera (not from the code under test).
#include <cmath>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "app/core/camera.h"

namespace {

using qs::app::CameraController;
using qs::app::CameraInput;

constexpr float kEps = 1e-5f;

void expect_vec(glm::vec3 v, float x, float y, float z, float eps = kEps) {
  EXPECT_NEAR(v.x, x, eps);
  EXPECT_NEAR(v.y, y, eps);
  EXPECT_NEAR(v.z, z, eps);
}

TEST(Camera, StartsWhereTheBookDoes) {
  const CameraController c;
  // Exact: the first frame must equal the headless camera.
  EXPECT_EQ(c.position(), glm::vec3(0.0f, 2.0f, -15.0f));
  EXPECT_EQ(c.look(), glm::vec3(0.0f, 0.0f, 1.0f));
  EXPECT_EQ(c.up(), glm::vec3(0.0f, 1.0f, 0.0f));
  EXPECT_EQ(c.right(), glm::vec3(1.0f, 0.0f, 0.0f));
}

TEST(Camera, UpdateWithoutInputKeepsTheStartPoseExactly) {
  CameraController c;
  for (int i = 0; i < 100; ++i) c.update({}, 1.0f / 60.0f);
  EXPECT_EQ(c.position(), glm::vec3(0.0f, 2.0f, -15.0f));
  EXPECT_EQ(c.look(), glm::vec3(0.0f, 0.0f, 1.0f));
  EXPECT_EQ(c.up(), glm::vec3(0.0f, 1.0f, 0.0f));
  EXPECT_EQ(c.right(), glm::vec3(1.0f, 0.0f, 0.0f));
}

TEST(Camera, WalksAtTenUnitsPerSecond) {
  CameraController c;
  CameraInput w;
  w.forward = true;
  for (int i = 0; i < 60; ++i) c.update(w, 1.0f / 60.0f);  // one second of W
  expect_vec(c.position(), 0.0f, 2.0f, -5.0f, 1e-4f);
  CameraInput s;
  s.back = true;
  c.update(s, 0.5f);  // half a second of S
  expect_vec(c.position(), 0.0f, 2.0f, -10.0f, 1e-4f);
}

TEST(Camera, StrafesAlongRight) {
  CameraController c;
  CameraInput a;
  a.left = true;
  c.update(a, 0.25f);
  expect_vec(c.position(), -2.5f, 2.0f, -15.0f);
  CameraInput d;
  d.right = true;
  c.update(d, 1.0f);
  expect_vec(c.position(), 7.5f, 2.0f, -15.0f);
}

TEST(Camera, OppositeKeysCancel) {
  CameraController c;
  CameraInput in;
  in.forward = in.back = in.left = in.right = true;
  c.update(in, 1.0f);
  expect_vec(c.position(), 0.0f, 2.0f, -15.0f);
}

TEST(Camera, DragRightYawsAboutWorldYAtQuarterDegreePerPixel) {
  CameraController c;
  CameraInput in;
  in.drag_dx = 360.0f;  // 90 degrees: looking down +z turns to +x (right-hand side of the image)
  c.update(in, 0.0f);
  expect_vec(c.look(), 1.0f, 0.0f, 0.0f);
  expect_vec(c.right(), 0.0f, 0.0f, -1.0f);
  expect_vec(c.up(), 0.0f, 1.0f, 0.0f);
  expect_vec(c.position(), 0.0f, 2.0f, -15.0f);
  // Now W moves along +x.
  CameraInput w;
  w.forward = true;
  c.update(w, 1.0f);
  expect_vec(c.position(), 10.0f, 2.0f, -15.0f, 1e-4f);
}

TEST(Camera, DragDownPitchesAboutRightAndLooksDown) {
  CameraController c;
  CameraInput in;
  in.drag_dy = 120.0f;  // 30 degrees
  c.update(in, 0.0f);
  const float s = 0.5f, co = std::sqrt(3.0f) / 2.0f;
  expect_vec(c.look(), 0.0f, -s, co);
  expect_vec(c.up(), 0.0f, co, s);
  expect_vec(c.right(), 1.0f, 0.0f, 0.0f);
}

TEST(Camera, PitchIsAboutTheCameraRightAxisAfterAYaw) {
  CameraController c;
  CameraInput yaw;
  yaw.drag_dx = 360.0f;  // now looking +x, right = -z
  c.update(yaw, 0.0f);
  CameraInput pitch;
  pitch.drag_dy = 180.0f;  // 45 degrees down
  c.update(pitch, 0.0f);
  const float h = std::sqrt(0.5f);
  expect_vec(c.look(), h, -h, 0.0f);
  expect_vec(c.right(), 0.0f, 0.0f, -1.0f);
}

TEST(Camera, YawIsAboutWorldYEvenWhenPitched) {
  CameraController c;
  CameraInput pitch;
  pitch.drag_dy = 120.0f;  // 30 degrees down
  c.update(pitch, 0.0f);
  CameraInput yaw;
  yaw.drag_dx = 360.0f;  // 90 degrees about world Y: the look keeps its height
  c.update(yaw, 0.0f);
  expect_vec(c.look(), std::sqrt(3.0f) / 2.0f, -0.5f, 0.0f);
  expect_vec(c.right(), 0.0f, 0.0f, -1.0f);
}

TEST(Camera, BasisStaysOrthonormalAfterManyDrags) {
  CameraController c;
  for (int i = 0; i < 10000; ++i) {
    CameraInput in;
    in.drag_dx = static_cast<float>((i * 7) % 13) - 6.0f;
    in.drag_dy = static_cast<float>((i * 5) % 11) - 5.0f;
    c.update(in, 0.0f);
  }
  EXPECT_NEAR(glm::length(c.look()), 1.0f, 1e-5f);
  EXPECT_NEAR(glm::length(c.up()), 1.0f, 1e-5f);
  EXPECT_NEAR(glm::length(c.right()), 1.0f, 1e-5f);
  EXPECT_NEAR(glm::dot(c.look(), c.up()), 0.0f, 1e-5f);
  EXPECT_NEAR(glm::dot(c.look(), c.right()), 0.0f, 1e-5f);
  EXPECT_NEAR(glm::dot(c.up(), c.right()), 0.0f, 1e-5f);
}

TEST(Camera, ResetReturnsToTheStart) {
  CameraController c;
  CameraInput in;
  in.forward = true;
  in.drag_dx = 33.0f;
  c.update(in, 1.0f);
  c.reset();
  EXPECT_EQ(c.position(), glm::vec3(0.0f, 2.0f, -15.0f));
  EXPECT_EQ(c.look(), glm::vec3(0.0f, 0.0f, 1.0f));
}

// Held-key integration with synthetic times: a press of 0.05 s moves 0.5 units whatever the frame
// rate (10 units/s × 0.05 s), where "key down at frame start × previous dt" would move a whole frame's
// worth at 2 fps (5 units) or nothing if the press fell between two samples.
using qs::app::HeldSeconds;
using qs::app::KeyHold;

// Presses W at `press`, releases at `release`, and moves once per frame at 1/fps steps over [0, 1].
float walked_distance(double press, double release, double fps) {
  CameraController c;
  KeyHold w;
  bool pressed = false, released = false;
  for (int frame = 0; frame * (1.0 / fps) <= 1.0 + 1e-9; ++frame) {
    const double now = frame / fps;
    // Events arrive between frames, stamped with their own time (as GLFW's callbacks do).
    if (!pressed && press <= now) {
      w.press(press);
      pressed = true;
    }
    if (!released && release <= now) {
      w.release(release);
      released = true;
    }
    c.move(HeldSeconds{.forward = w.take(now)});
  }
  return c.position().z - (-15.0f);
}

TEST(Camera, ShortPressMovesTheSameDistanceAtAnyFrameRate) {
  for (double fps : {2.0, 7.0, 30.0, 60.0, 144.0}) {
    EXPECT_NEAR(walked_distance(0.31, 0.36, fps), 0.5f, 1e-4f) << fps << " fps";
    EXPECT_NEAR(walked_distance(0.10, 0.85, fps), 7.5f, 1e-4f) << fps << " fps";
  }
}

TEST(KeyHold, CountsOnlyTheTimeDownAndSplitsAcrossTakes) {
  KeyHold k;
  EXPECT_EQ(k.take(1.0), 0.0);
  k.press(1.25);
  k.press(1.3);  // auto-repeat / a second press while down: ignored
  EXPECT_NEAR(k.take(1.5), 0.25, 1e-12);
  EXPECT_TRUE(k.down());
  k.release(1.75);
  k.release(1.8);  // ignored: already up
  k.press(1.9);
  k.release(1.95);
  EXPECT_NEAR(k.take(2.0), 0.25 + 0.05, 1e-12);
  EXPECT_EQ(k.take(3.0), 0.0);
  EXPECT_FALSE(k.down());
}

TEST(Camera, OppositeKeysCancelAndStrafeUsesTheRightVector) {
  CameraController c;
  c.move(HeldSeconds{.forward = 0.2, .back = 0.2, .left = 0.1, .right = 0.3});
  expect_vec(c.position(), 2.0f, 2.0f, -15.0f);  // strafe (0.3 − 0.1) s × 10 units/s along +x
}

}  // namespace
