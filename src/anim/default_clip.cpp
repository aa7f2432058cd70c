#include <numbers>

#include "anim/clip.h"

namespace qs::anim {

// QuatApp::DefineSkullAnimation, key for key.
Clip default_clip() {
  const auto deg = [](float d) { return d * std::numbers::pi_v<float> / 180.0f; };
  const math::Quat q0 = math::from_axis_angle({0.0f, 1.0f, 0.0f}, deg(30.0f));
  const math::Quat q1 = math::from_axis_angle({1.0f, 1.0f, 2.0f}, deg(45.0f));
  const math::Quat q2 = math::from_axis_angle({0.0f, 1.0f, 0.0f}, deg(-30.0f));
  const math::Quat q3 = math::from_axis_angle({1.0f, 0.0f, 0.0f}, deg(70.0f));
  std::vector<Keyframe> keys(5);
  keys[0] = {0.0f, {-7.0f, 0.0f, 0.0f}, glm::vec3(0.25f), q0};
  keys[1] = {2.0f, {0.0f, 2.0f, 10.0f}, glm::vec3(0.5f), q1};
  keys[2] = {4.0f, {7.0f, 0.0f, 0.0f}, glm::vec3(0.25f), q2};
  keys[3] = {6.0f, {0.0f, 1.0f, -10.0f}, glm::vec3(0.5f), q3};
  keys[4] = {8.0f, {-7.0f, 0.0f, 0.0f}, glm::vec3(0.25f), q0};
  return Clip::build(std::move(keys), true);
}

}  // namespace qs::anim
