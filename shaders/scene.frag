#version 450
#extension GL_GOOGLE_include_directive : require
#include "scene_common.glsl"

layout(location = 0) in vec3 in_position_w;
layout(location = 1) in vec3 in_normal_w;
layout(location = 2) in vec2 in_uv;

layout(location = 0) out vec4 out_color;

// Schlick's approximation of the Fresnel reflectance, evaluated for the half vector h and light L.
vec3 schlick_fresnel(vec3 r0, vec3 h, vec3 l) {
  float f0 = 1.0 - clamp(dot(h, l), 0.0, 1.0);
  return r0 + (1.0 - r0) * (f0 * f0 * f0 * f0 * f0);
}

// Normalized Blinn-Phong: shininess m = (1 - roughness) * 256, normalization (m + 8) / 8, and the
// specular term squashed into [0, 1) by spec / (spec + 1) because the target is LDR.
vec3 blinn_phong(vec3 strength, vec3 l, vec3 n, vec3 to_eye, vec3 albedo, vec3 r0, float roughness) {
  float m = (1.0 - roughness) * 256.0;
  vec3 h = normalize(to_eye + l);
  float roughness_factor = (m + 8.0) * pow(max(dot(h, n), 0.0), m) / 8.0;
  vec3 spec = schlick_fresnel(r0, h, l) * roughness_factor;
  spec = spec / (spec + 1.0);
  return (albedo + spec) * strength;
}

void main() {
  Object o = objects[draw.object];
  Material mat = materials[o.material.x];
  vec4 albedo = texture(diffuse_map, in_uv) * mat.albedo;
  vec3 n = normalize(in_normal_w);
  vec3 to_eye = normalize(pass.eye.xyz - in_position_w);
  vec3 color = pass.ambient.rgb * albedo.rgb;
  for (int i = 0; i < 3; ++i) {
    vec3 l = -pass.lights[i].direction.xyz;
    float ndotl = max(dot(l, n), 0.0);
    color += blinn_phong(pass.lights[i].strength.rgb * ndotl, l, n, to_eye, albedo.rgb,
                         mat.fresnel_roughness.xyz, mat.fresnel_roughness.w);
  }
  out_color = vec4(color, 1.0);  // alpha forced to 1: PNGs are opaque
}
