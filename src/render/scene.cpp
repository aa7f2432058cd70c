#include "render/scene.h"

#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>

#include "assets/shapes.h"

namespace qs::render {

Scene make_quat_demo_scene(assets::Mesh skull) {
  Scene s;
  enum Mesh : std::uint32_t { kGrid, kBox, kCylinder, kSphere, kSkull };
  s.meshes.push_back(assets::make_grid(20.0f, 30.0f, 60, 40));
  s.meshes.push_back(assets::make_box(1.0f, 1.0f, 1.0f));
  s.meshes.push_back(assets::make_cylinder(0.5f, 0.3f, 3.0f, 20, 20));
  s.meshes.push_back(assets::make_sphere(0.5f, 20, 20));
  s.meshes.push_back(std::move(skull));

  s.textures = {"bricks", "stone", "tile", "white"};
  enum Material : std::uint32_t { kBricks, kStone, kTile, kSkullMat };
  s.materials = {
      {.name = "bricks", .fresnel_r0 = glm::vec3(0.1f), .roughness = 0.3f, .texture = 0},
      {.name = "stone", .fresnel_r0 = glm::vec3(0.01f), .roughness = 0.25f, .texture = 1},
      {.name = "tile",
       .albedo = glm::vec4(0.9f, 0.9f, 0.9f, 1.0f),
       .fresnel_r0 = glm::vec3(0.2f),
       .roughness = 0.1f,
       .texture = 2},
      {.name = "skull",
       .albedo = glm::vec4(0.9f, 0.9f, 0.9f, 1.0f),
       .fresnel_r0 = glm::vec3(0.2f),
       .roughness = 0.2f,
       .texture = 3},
  };

  const glm::mat4 I{1.0f};
  s.items.push_back({.mesh = kSkull, .material = kSkullMat, .animated = true});
  s.items.push_back({.mesh = kBox,
                     .material = kStone,
                     .world = glm::scale(glm::translate(I, {0.0f, 0.5f, 0.0f}), {3.0f, 1.0f, 3.0f})});
  s.items.push_back({.mesh = kGrid, .material = kTile, .tex_transform = glm::scale(I, {8.0f, 8.0f, 1.0f})});
  const glm::mat4 brick_uv = glm::scale(I, {1.5f, 2.0f, 1.0f});
  for (int i = 0; i < 5; ++i) {
    const float z = -10.0f + float(i) * 5.0f;
    for (float x : {-5.0f, 5.0f}) {
      s.items.push_back({.mesh = kCylinder,
                         .material = kBricks,
                         .world = glm::translate(I, {x, 1.5f, z}),
                         .tex_transform = brick_uv});
      s.items.push_back({.mesh = kSphere, .material = kStone, .world = glm::translate(I, {x, 3.5f, z})});
    }
  }

  s.ambient = {0.25f, 0.25f, 0.35f, 1.0f};
  s.lights[0] = {glm::vec3(0.6f), {0.57735f, -0.57735f, 0.57735f}};
  s.lights[1] = {glm::vec3(0.3f), {-0.57735f, -0.57735f, 0.57735f}};
  s.lights[2] = {glm::vec3(0.15f), {0.0f, -0.707f, -0.707f}};
  s.clear_color = {0.690196f, 0.768628f, 0.870588f, 1.0f};
  return s;
}

glm::mat4 view_matrix(const Camera& c) {
  return glm::lookAtLH(c.eye, c.eye + c.look, c.up);
}

glm::mat4 projection_matrix(const Camera& c, float aspect) {
  glm::mat4 p = glm::perspectiveLH_ZO(c.fov_y, aspect, c.near_z, c.far_z);
  p[1][1] = -p[1][1];  // Vulkan clip space: +y is down
  return p;
}

}  // namespace qs::render
