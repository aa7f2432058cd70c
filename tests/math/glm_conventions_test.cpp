// The GLM conventions qs_glm gives every target (cmake/defaults.cmake): glm's clip-space functions use
// Vulkan's [0,1] depth. A target built without them would get OpenGL's [-1,1] from the same call.
#include <gtest/gtest.h>

#include <glm/ext/matrix_clip_space.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

namespace {

static_assert(GLM_CONFIG_CLIP_CONTROL & GLM_CLIP_CONTROL_ZO_BIT,
              "GLM_FORCE_DEPTH_ZERO_TO_ONE is not defined");

TEST(GlmConventions, PerspectiveMapsNearToZeroAndFarToOne) {
  const float near_z = 0.5f, far_z = 100.0f;
  const glm::mat4 p = glm::perspective(0.8f, 4.0f / 3.0f, near_z, far_z);  // right-handed: looks along -z
  const glm::vec4 at_near = p * glm::vec4(0, 0, -near_z, 1), at_far = p * glm::vec4(0, 0, -far_z, 1);
  EXPECT_NEAR(at_near.z / at_near.w, 0.0f, 1e-6f);
  EXPECT_NEAR(at_far.z / at_far.w, 1.0f, 1e-6f);
}

}  // namespace
