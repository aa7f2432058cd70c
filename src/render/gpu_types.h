// C++ mirrors of the shader interface in shaders/scene_common.glsl (std140 UBO, std430 SSBOs).
#pragma once

#include <array>
#include <cstdint>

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

// A skinned mesh's second vertex stream (binding 1; shaders/scene_skinned.vert).
struct SkinVertex {
  std::array<std::uint16_t, 4> joints;  // R16G16B16A16_UINT: palette indices
  glm::vec4 weights;                    // ≥ 0, summing to 1
};
static_assert(sizeof(SkinVertex) == 24);

// One joint of the palette (set 2, six RGBA32F texels of a uniform texel buffer): LBS reads the matrix,
// DQS the dual quaternion (x, y, z, w order, both parts), or the matrix when the joint is not rigid
// (anim/skinning.h's fallback). The matrix is kept as its top three rows: palette matrices are affine
// (TRS world x inverse bind), and a 3x4 blend is a quarter less work per influence than a 4x4 one in
// the vertex shader.
struct GpuJoint {
  glm::vec4 rows[3];  // world x inverse bind, the mesh's space: rows 0-2 (row 3 is 0, 0, 0, 1)
  glm::vec4 real;     // the matrix's unit dual quaternion r + εd (DQS frames only)
  glm::vec4 dual;
  glm::vec4 rigid;  // x: 1 when the matrix is rigid (math::is_rigid), else 0 (DQS frames only)
};
static_assert(sizeof(GpuJoint) == 96);

}  // namespace qs::render
