#include "app/core/camera.h"

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/mat3x3.hpp>
#include <glm/trigonometric.hpp>

namespace qs::app {

namespace {

// Rotation by `radians` about unit `axis`. Numerically the same action on coordinates as D3D's
// XMMatrixRotationAxis in the book (e.g. about +y, +z turns towards +x for a positive angle).
glm::mat3 rotation(glm::vec3 axis, float radians) {
  return glm::mat3(glm::rotate(glm::mat4(1.0f), radians, axis));
}

}  // namespace

void KeyHold::press(double t) {
  if (down_) return;
  down_ = true;
  since_ = t;
}

void KeyHold::release(double t) {
  if (!down_) return;
  down_ = false;
  if (t > since_) held_ += t - since_;
}

double KeyHold::take(double now) {
  if (down_ && now > since_) {
    held_ += now - since_;
    since_ = now;
  }
  const double h = held_;
  held_ = 0.0;
  return h;
}

void CameraController::move(const HeldSeconds& h) {
  const double walk_s = h.forward - h.back, strafe_s = h.right - h.left;
  if (walk_s != 0.0) walk(static_cast<float>(kCameraSpeed * walk_s));
  if (strafe_s != 0.0) strafe(static_cast<float>(kCameraSpeed * strafe_s));
}

void CameraController::walk(float d) {
  position_ += d * look_;
}
void CameraController::strafe(float d) {
  position_ += d * right_;
}

void CameraController::pitch(float radians) {
  const glm::mat3 r = rotation(right_, radians);
  up_ = r * up_;
  look_ = r * look_;
}

void CameraController::rotate_y(float radians) {
  const glm::mat3 r = rotation(glm::vec3(0.0f, 1.0f, 0.0f), radians);
  right_ = r * right_;
  up_ = r * up_;
  look_ = r * look_;
}

void CameraController::update(const CameraInput& in, float dt) {
  const float step = kCameraSpeed * dt;
  if (in.forward) walk(step);
  if (in.back) walk(-step);
  if (in.left) strafe(-step);
  if (in.right) strafe(step);
  if (in.drag_dx != 0.0f || in.drag_dy != 0.0f) {
    pitch(glm::radians(kCameraDegreesPerPixel * in.drag_dy));
    rotate_y(glm::radians(kCameraDegreesPerPixel * in.drag_dx));
  }
  orthonormalize();
}

// Camera::UpdateViewMatrix: L = normalize(L), U = normalize(L × R), R = U × L. Exact for the start pose,
// so the first frame's view equals the headless camera's bit for bit.
void CameraController::orthonormalize() {
  look_ = glm::normalize(look_);
  up_ = glm::normalize(glm::cross(look_, right_));
  right_ = glm::cross(up_, look_);
}

}  // namespace qs::app
