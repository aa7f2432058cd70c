#version 450
#extension GL_GOOGLE_include_directive : require
#include "scene_common.glsl"

// scene.vert for a skinned mesh (issue 22): the bind-pose vertex is first skinned in the mesh's space by
// up to four palette joints, then placed by the object's world matrix. The formulas are
// anim/skinning.h's (docs/skinning.md), line for line; the C++ mirrors are render/gpu_types.h's
// SkinVertex and GpuJoint.

// 0: linear blend skinning; 1: dual-quaternion skinning, every joint rigid; 2: dual-quaternion
// skinning with the per-vertex LBS fallback for joints that are not (render::SkinningResources).
layout(constant_id = 0) const uint kSkinMode = 0;
// Influences read per vertex, 1 to 4: the mesh's most (past its last weighted one a vertex's
// influences all have weight 0, so they add nothing), so a mesh of one or two influences per vertex
// reads no palette entries it does not use.
layout(constant_id = 1) const int kInfluences = 4;

layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;
layout(location = 2) in vec2 in_uv;
layout(location = 3) in uvec4 in_joints;
layout(location = 4) in vec4 in_weights;

layout(location = 0) out vec3 out_position_w;
layout(location = 1) out vec3 out_normal_w;
layout(location = 2) out vec2 out_uv;

// The palette, a uniform texel buffer of RGBA32F texels: joint j is texels 6j to 6j + 5 (GpuJoint):
// the top three rows of world x inverse bind (the matrix is affine), then for DQS frames its unit dual
// quaternion r + εd (x, y, z, w) and its rigid flag (x: 1.0 when rigid). A texel fetch rather than a
// storage-buffer read because lavapipe loads each lane's scalar of a storage buffer at a varying index
// in a loop, and fetches a texel per lane in one gather: the process time LBS adds to a 20k-vertex
// mesh's frame halves (docs/performance.md).
layout(set = 2, binding = 0) uniform samplerBuffer palette;
vec4 joint_row(uint j, int r) { return texelFetch(palette, int(j) * 6 + r); }
vec4 joint_real(uint j) { return texelFetch(palette, int(j) * 6 + 3); }
vec4 joint_dual(uint j) { return texelFetch(palette, int(j) * 6 + 4); }
bool joint_rigid(uint j) { return texelFetch(palette, int(j) * 6 + 5).x != 0.0; }

// LBS: M = Σ wᵢ·palette[jᵢ]; p' = M·p, n' = M₃ₓ₃·n (M as its three rows).
void skin_lbs(out vec3 p, out vec3 n) {
  vec4 r0 = vec4(0.0), r1 = vec4(0.0), r2 = vec4(0.0);
  for (int i = 0; i < kInfluences; ++i) {
    uint j = in_joints[i];
    float w = in_weights[i];  // 0 adds nothing: no branch (the fetches cost no less behind one)
    r0 += joint_row(j, 0) * w;
    r1 += joint_row(j, 1) * w;
    r2 += joint_row(j, 2) * w;
  }
  vec4 p1 = vec4(in_position, 1.0);
  p = vec3(dot(r0, p1), dot(r1, p1), dot(r2, p1));
  n = vec3(dot(r0.xyz, in_normal), dot(r1.xyz, in_normal), dot(r2.xyz, in_normal));
}

// Kavan et al.'s DLB: b = Σ wᵢ sᵢ q̂ᵢ with sᵢ = -1 where q̂ᵢ.real is in the other hemisphere from the
// first influence's, c = b / |b.real|, then the rigid motion of c applied to p and n.
void skin_dqs(out vec3 p, out vec3 n) {
  vec4 r0 = joint_real(in_joints.x);
  vec4 br = in_weights.x * r0, bd = in_weights.x * joint_dual(in_joints.x);
  for (int i = 1; i < kInfluences; ++i) {
    vec4 r = joint_real(in_joints[i]), d = joint_dual(in_joints[i]);
    float s = dot(r0, r) >= 0.0 ? in_weights[i] : -in_weights[i];  // weight 0 adds nothing
    br += s * r;
    bd += s * d;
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
  for (int i = 0; i < kInfluences; ++i)
    if (in_weights[i] > 0.0 && !joint_rigid(in_joints[i])) return false;
  return true;
}

void main() {
  vec3 p, n;
  if (kSkinMode == 1u || (kSkinMode == 2u && all_rigid()))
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
