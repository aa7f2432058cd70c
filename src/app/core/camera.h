// First-person camera controller, a port of Luna's Camera as QuatApp drives it: W/S walk along the
// look vector and A/D strafe along the right vector at 10 units/s; a left-drag turns by 0.25° per pixel,
// pitching about the camera's right axis (dy) and yawing about the world Y axis (dx). Pure math: no
// GLFW, no Vulkan, so it is unit-tested on its own. Left-handed like the book (x right, y up, z into the
// screen), matching render::view_matrix.
#pragma once

#include <glm/vec3.hpp>

namespace qs::app {

inline constexpr float kCameraSpeed = 10.0f;            // units per second (QuatApp::OnKeyboardInput)
inline constexpr float kCameraDegreesPerPixel = 0.25f;  // QuatApp::OnMouseMove

// One movement key's hold, from its press and release times (seconds on any one clock), so movement is
// integrated over the time the key was really down, not "down at frame start × last frame's dt" (which
// overshoots a short press at a low frame rate).
class KeyHold {
 public:
  void press(double t);    // a repeated press while down is ignored
  void release(double t);  // a release while up is ignored
  // Seconds the key was down in (previous take, now]; a key still down counts up to `now`.
  double take(double now);
  bool down() const { return down_; }

 private:
  bool down_ = false;
  double since_ = 0.0;  // press time, or the last take while down
  double held_ = 0.0;   // seconds down since the last take, from finished holds
};

// Seconds each movement key was held since the last move (KeyHold::take).
struct HeldSeconds {
  double forward = 0.0, back = 0.0, left = 0.0, right = 0.0;  // W, S, A, D
};

// What the user held or dragged since the last update.
struct CameraInput {
  bool forward = false, back = false, left = false, right = false;  // W, S, A, D
  float drag_dx = 0.0f, drag_dy = 0.0f;  // left-button drag in pixels (+x right, +y down)
};

class CameraController {
 public:
  // The book's start: at (0, 2, −15) looking down +z (the headless render's camera).
  CameraController() = default;

  void walk(float d);            // along look
  void strafe(float d);          // along right
  void pitch(float radians);     // about right: positive looks down (screen y grows downwards)
  void rotate_y(float radians);  // about world Y: positive turns right

  // Applies one frame of input: movement × dt, then the drag (pitch, then yaw, as the book), then
  // re-orthonormalizes the basis (Camera::UpdateViewMatrix) so rounding never skews it.
  void update(const CameraInput& in, float dt_seconds);
  // Moves by kCameraSpeed × the seconds each key was held (walk, then strafe); the window uses this,
  // with update() for the drag only.
  void move(const HeldSeconds& held);

  glm::vec3 position() const { return position_; }
  glm::vec3 right() const { return right_; }
  glm::vec3 up() const { return up_; }
  glm::vec3 look() const { return look_; }
  // Back to the start pose (the window's R key).
  void reset() { *this = CameraController(); }

 private:
  void orthonormalize();

  glm::vec3 position_{0.0f, 2.0f, -15.0f};
  glm::vec3 right_{1.0f, 0.0f, 0.0f};
  glm::vec3 up_{0.0f, 1.0f, 0.0f};
  glm::vec3 look_{0.0f, 0.0f, 1.0f};
};

}  // namespace qs::app
