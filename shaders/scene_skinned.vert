#version 450
#extension GL_GOOGLE_include_directive : require
#include "scene_common.glsl"

// scene.vert for a skinned mesh (issue 22): the bind-pose vertex is first skinned in the mesh's space by
// up to four palette joints, then placed by the object's world matrix. The formulas are
// anim/skinning.h's (docs/skinning.md), line for line; the C++ mirrors are render/gpu_types.h's
// SkinVertex and GpuJoint.

// 0: linear blend skinning, 1: dual-quaternion skinning (render::SkinMode).
layout(constant_id = 0) const uint kSkinMode = 0;

layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;
layout(location = 2) in vec2 in_uv;
layout(location = 3) in uvec4 in_joints;
layout(location = 4) in vec4 in_weights;

layout(location = 0) out vec3 out_position_w;
layout(location = 1) out vec3 out_normal_w;
layout(location = 2) out vec2 out_uv;

struct Joint {
  mat4 matrix;  // world x inverse bind
  vec4 real;    // its unit dual quaternion r + εd (x, y, z, w), DQS frames only
  vec4 dual;
  uvec4 flags;  // x: 1 when the matrix is rigid, DQS frames only
};
layout(set = 2, binding = 0, std430) readonly buffer Palette { Joint joints[]; } palette;

// LBS: M = Σ wᵢ·palette[jᵢ]; p' = M·p, n' = M₃ₓ₃·n.
void skin_lbs(out vec3 p, out vec3 n) {
  mat4 m = palette.joints[in_joints.x].matrix * in_weights.x + palette.joints[in_joints.y].matrix * in_weights.y +
           palette.joints[in_joints.z].matrix * in_weights.z + palette.joints[in_joints.w].matrix * in_weights.w;
  p = (m * vec4(in_position, 1.0)).xyz;
  n = mat3(m) * in_normal;
}

// Kavan et al.'s DLB: b = Σ wᵢ sᵢ q̂ᵢ with sᵢ = -1 where q̂ᵢ.real is in the other hemisphere from the
// first influence's, c = b / |b.real|, then the rigid motion of c applied to p and n.
void skin_dqs(out vec3 p, out vec3 n) {
  vec4 r0 = palette.joints[in_joints.x].real;
  vec4 br = vec4(0.0), bd = vec4(0.0);
  for (int i = 0; i < 4; ++i) {
    Joint j = palette.joints[in_joints[i]];
    float s = (i == 0 || dot(r0, j.real) >= 0.0) ? in_weights[i] : -in_weights[i];
    br += s * j.real;
    bd += s * j.dual;
  }
  float inv = 1.0 / length(br);
  br *= inv;
  bd *= inv;
  vec3 r = br.xyz;
  p = in_position + 2.0 * cross(r, cross(r, in_position) + br.w * in_position) +
      2.0 * (br.w * bd.xyz - bd.w * r + cross(r, bd.xyz));
  n = in_normal + 2.0 * cross(r, cross(r, in_normal) + br.w * in_normal);
}

// anim::skin_dqs's fallback: a vertex with a weighted influence on a joint that is not rigid (scale,
// shear, reflection: no dual quaternion holds it) is skinned by LBS.
bool all_rigid() {
  for (int i = 0; i < 4; ++i)
    if (in_weights[i] > 0.0 && palette.joints[in_joints[i]].flags.x == 0u) return false;
  return true;
}

void main() {
  vec3 p, n;
  if (kSkinMode == 1u && all_rigid())
    skin_dqs(p, n);
  else
    skin_lbs(p, n);
  Object o = objects[draw.object];
  vec4 pw = o.world * vec4(p, 1.0);
  out_position_w = pw.xyz;
  out_normal_w = mat3(o.world) * n;  // the world matrix has a uniform scale (scene.vert's reasoning)
  gl_Position = pass.view_proj * pw;
  out_uv = (materials[o.material.x].transform * (o.tex_transform * vec4(in_uv, 0.0, 1.0))).xy;
}
