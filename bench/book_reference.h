// The book's per-sample work, written here as the baselines of the benchmarks (anim_bench,
// skeleton_bench): BoneAnimation::Interpolate's linear key scan from the start, lerp,
// XMQuaternionSlerp (per-sample dot, sign flip, sqrt, atan2 and two sines), then
// XMMatrixAffineTransformation as matrix products S·R·T.
#pragma once

#include <cmath>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "anim/keyframe.h"

namespace qs::bench {

using qs::anim::Keyframe;
using qs::math::Quat;

// --- baseline: what the original does, per sample -------------------------------------------------
inline Quat xm_slerp(Quat q0, Quat q1, float t) {  // XMQuaternionSlerp (scalar path)
  float cos_omega = q0.x * q1.x + q0.y * q1.y + q0.z * q1.z + q0.w * q1.w;
  const float sign = cos_omega < 0 ? -1.0f : 1.0f;
  cos_omega *= sign;
  float s0, s1;
  if (cos_omega < 1.0f - 0.00001f) {
    const float sin_omega = std::sqrt(1.0f - cos_omega * cos_omega);
    const float omega = std::atan2(sin_omega, cos_omega);
    s0 = std::sin((1.0f - t) * omega) / sin_omega;
    s1 = std::sin(t * omega) / sin_omega;
  } else {
    s0 = 1.0f - t;
    s1 = t;
  }
  s1 *= sign;
  return {s0 * q0.x + s1 * q1.x, s0 * q0.y + s1 * q1.y, s0 * q0.z + s1 * q1.z, s0 * q0.w + s1 * q1.w};
}

inline glm::mat4 xm_affine(glm::vec3 s, Quat q, glm::vec3 p) {  // XMMatrixAffineTransformation(S, 0, Q, P)
  const glm::mat4 S = glm::scale(glm::mat4(1.0f), s);
  const glm::mat4 R = glm::mat4_cast(glm::quat(q.w, q.x, q.y, q.z));
  const glm::mat4 T = glm::translate(glm::mat4(1.0f), p);
  return T * R * S;
}

inline glm::mat4 baseline_interpolate(const std::vector<Keyframe>& keys, float t) {
  if (t <= keys.front().time)
    return xm_affine(keys.front().scale, keys.front().rotation, keys.front().translation);
  if (t >= keys.back().time)
    return xm_affine(keys.back().scale, keys.back().rotation, keys.back().translation);
  for (std::size_t i = 0; i + 1 < keys.size(); ++i) {
    if (t >= keys[i].time && t <= keys[i + 1].time) {
      const float u = (t - keys[i].time) / (keys[i + 1].time - keys[i].time);
      const glm::vec3 s = keys[i].scale + u * (keys[i + 1].scale - keys[i].scale);
      const glm::vec3 p = keys[i].translation + u * (keys[i + 1].translation - keys[i].translation);
      return xm_affine(s, xm_slerp(keys[i].rotation, keys[i + 1].rotation, u), p);
    }
  }
  return glm::mat4(1.0f);
}

}  // namespace qs::bench
