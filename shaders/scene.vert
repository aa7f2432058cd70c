#version 450
#extension GL_GOOGLE_include_directive : require
#include "scene_common.glsl"

layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;
layout(location = 2) in vec2 in_uv;

layout(location = 0) out vec3 out_position_w;
layout(location = 1) out vec3 out_normal_w;
layout(location = 2) out vec2 out_uv;

void main() {
  Object o = objects[draw.object];
  vec4 pw = o.world * vec4(in_position, 1.0);
  out_position_w = pw.xyz;
  // The book transforms normals by the world matrix itself. That is exact here: every object has a
  // uniform scale, except the box, whose axis-aligned normals survive its non-uniform scale.
  out_normal_w = mat3(o.world) * in_normal;
  gl_Position = pass.view_proj * pw;
  out_uv = (materials[o.material.x].transform * (o.tex_transform * vec4(in_uv, 0.0, 1.0))).xy;
}
