// Shared declarations of scene.vert / scene.frag; the C++ mirror is src/render/gpu_types.h (std140/std430).

struct Light {
  vec4 strength;   // rgb
  vec4 direction;  // xyz: the direction the light travels
};

// Per-pass data, one copy per frame in flight.
layout(set = 0, binding = 0, std140) uniform Pass {
  mat4 view;
  mat4 proj;
  mat4 view_proj;
  vec4 eye;      // xyz
  vec4 ambient;  // rgb
  Light lights[3];
  vec4 time;     // x: animation time in seconds
} pass;

struct Object {
  mat4 world;
  mat4 tex_transform;
  uvec4 material;  // x: index into materials
};
layout(set = 0, binding = 1, std430) readonly buffer Objects { Object objects[]; };

struct Material {
  vec4 albedo;
  vec4 fresnel_roughness;  // xyz: FresnelR0, w: roughness
  mat4 transform;
};
layout(set = 0, binding = 2, std430) readonly buffer Materials { Material materials[]; };

layout(set = 1, binding = 0) uniform sampler2D diffuse_map;

layout(push_constant) uniform Draw { uint object; } draw;
