// C++ mirrors of the shader interface in shaders/scene_common.glsl (std140 UBO, std430 SSBOs).
#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace qs::render {

struct Vertex {
  glm::vec3 position;
  glm::vec3 normal;
  glm::vec2 uv;
};
static_assert(sizeof(Vertex) == 32);

struct GpuLight {
  glm::vec4 strength;
  glm::vec4 direction;
};

struct GpuPass {
  glm::mat4 view;
  glm::mat4 proj;
  glm::mat4 view_proj;
  glm::vec4 eye;
  glm::vec4 ambient;
  GpuLight lights[3];
  glm::vec4 time;
};
static_assert(sizeof(GpuPass) == 3 * 64 + 2 * 16 + 3 * 32 + 16);

struct GpuObject {
  glm::mat4 world;
  glm::mat4 tex_transform;
  glm::uvec4 material;  // x: material index
};
static_assert(sizeof(GpuObject) == 144);

struct GpuMaterial {
  glm::vec4 albedo;
  glm::vec4 fresnel_roughness;
  glm::mat4 transform;
};
static_assert(sizeof(GpuMaterial) == 96);

}  // namespace qs::render
