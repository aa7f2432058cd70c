// Interpolation lab: one clip's rotation keys interpolated by the methods a student meets, side by side
// with the product's slerp (issue 13). Translation and scale always come from the clip itself; only the
// rotation between two rotation keys changes with the method. No Vulkan, no JSON.
//
// Methods, per rotation segment q0 -> q1 at u in [0, 1] (q1 flipped into q0's hemisphere first, as the
// product's slerp does):
//   slerp   sin((1-u)θ)/sinθ·q0 + sin(uθ)/sinθ·q1        the product's: constant angular speed
//   nlerp   normalize((1-u)·q0 + u·q1)                     right path, speed peaks mid-segment
//   lerp    (1-u)·q0 + u·q1, NOT normalized                its matrix also scales: |q|² shrinks the skull
//   euler   keys -> yaw-pitch-roll, each angle lerped      another path; gimbal trouble near ±90° pitch
//           (the shorter way round; roll about z first, then pitch about x, then yaw about y)
//   matrix  (1-u)·R(q0) + u·R(q1) element-wise             shear and shrink
//   squad   Shoemake's cubic through the keys (C¹)          smooth across keys (math::squad_control)
#pragma once

#include <array>
#include <optional>
#include <string_view>

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "anim/clip.h"

namespace qs::anim {

enum class Method : unsigned char { Slerp, Nlerp, Lerp, Euler, Matrix, Squad };
inline constexpr std::array<Method, 6> kAllMethods{Method::Slerp, Method::Nlerp,  Method::Lerp,
                                                   Method::Euler, Method::Matrix, Method::Squad};

const char* method_name(Method m);  // "slerp", "nlerp", "lerp", "euler", "matrix", "squad"
std::optional<Method> parse_method(std::string_view name);  // inverse of method_name; nullopt otherwise

// The rotation part (3x3, applied after scale, before translation) of `clip` at time t with its rotation
// track interpolated by `m`. Orthonormal for slerp, nlerp, euler, squad; for lerp and matrix it is the
// (non-rigid) matrix those methods really produce. Same clamping/looping rule as Clip::sample: before the
// first / after the last rotation key it is that key's rotation; at a key time it is that key exactly.
// Step segments stay step for every method.
glm::mat3 rotation_with(const Clip& clip, Method m, float t);

// The rotation of rotation_with(...) as a unit quaternion: the method's own quaternion for slerp, nlerp,
// squad and lerp (normalized: the nearest rotation of lerp's scaling matrix), the yaw-pitch-roll
// rotation for euler, the quaternion of the polar factor for matrix; in the hemisphere of the segment's
// first key. Where rotation_with holds a key, that key exactly. (`pose --method` prints it.)
math::Quat rotation_quat_with(const Clip& clip, Method m, float t);

// World matrix of the clip at t with the rotation by `m`: scale, then rotation_with(...), then translate.
// For m == Slerp and a non-cubic clip this equals world_matrix(clip.sample(t)) (within float rounding).
glm::mat4 world_matrix_with(const Clip& clip, Method m, float t);

// |ω(t)| in rad/s: the angular speed of the rotation part at t, by central differences of the nearest
// rotation (polar factor) of rotation_with(...), h = 1e-3 s, within the rotation segment that holds t:
// one-sided near its keys (and so at the clip's ends), so a key's kink or a step's jump never blends
// into a neighbour's speed; at a key's time, the speed of the segment that starts there. Finite for
// every t (computed in double). 0 where the rotation does not change (step segments, before the first /
// after the last key, NaN).
float angular_speed(const Clip& clip, Method m, float t);

// The unit direction of the skull's forward axis (+Z in the book's axes) under the nearest rotation of
// rotation_with(...) at t: the point on the unit sphere whose path the overlay inset draws.
glm::vec3 forward_axis(const Clip& clip, Method m, float t);

}  // namespace qs::anim
