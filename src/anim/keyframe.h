// Keyframed TRS animation: validated clip data (built once) and a tight runtime sampler.
// No Vulkan, no JSON here: the JSON format lives in src/io.
#pragma once

#include <array>
#include <cfloat>
#include <cstddef>
#include <optional>
#include <span>
#include <string_view>
#include <utility>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "math/affine.h"
#include "math/quat.h"

namespace qs::anim {

// Largest |component| of a key's translation or scale. Interpolation computes k0 + u·(k1 − k0) with
// u ∈ [0, 1]: with both keys within ±FLT_MAX/4 the difference, the product and the sum all stay below
// FLT_MAX, so every sampled pose and its world matrix are finite (3e38 would interpolate to inf).
inline constexpr float kMaxMagnitude = FLT_MAX / 4;  // about 8.5e37

// How the segment that *starts* at a key is interpolated. CubicSpline is glTF's: a Hermite curve through
// the two keys with the first key's out-tangent and the second key's in-tangent (see track.h); keyframe
// lists (JSON) have no tangents and use Linear, Step and Cubic. Cubic is the keyframes' smooth curve
// (JSON "cubic"), its tangents taken from the neighbouring keys: Catmull-Rom for translation and scale,
// Shoemake's SQUAD for the rotation (math::squad_control; see Clip::build).
enum class Interpolation : unsigned char { Linear, Step, CubicSpline, Cubic };

// The keyframes format's words for a keyframe list's interpolations, in that order: JSON's
// "interpolation" (src/io) and the glTF extras (src/assets) both use them.
inline constexpr std::array<std::pair<Interpolation, std::string_view>, 3> kInterpolationWords = {{
    {Interpolation::Linear, "linear"},
    {Interpolation::Step, "step"},
    {Interpolation::Cubic, "cubic"},
}};
// "linear", "step" or "cubic"; CubicSpline, which no keyframe list has, reads "linear".
inline std::string_view interpolation_word(Interpolation m) {
  for (const auto& [mode, word] : kInterpolationWords)
    if (mode == m) return word;
  return "linear";
}
inline std::optional<Interpolation> interpolation_from_word(std::string_view w) {
  for (const auto& [mode, word] : kInterpolationWords)
    if (word == w) return mode;
  return std::nullopt;
}

// Port of the lecture's Keyframe {TimePos, Translation, Scale, RotationQuat}.
struct Keyframe {
  float time = 0.0f;
  glm::vec3 translation{0.0f};
  glm::vec3 scale{1.0f};
  math::Quat rotation{};  // unit quaternion, (x, y, z, w)
  Interpolation interpolation = Interpolation::Linear;
};

// A sampled pose: translation, scale, rotation.
struct Pose {
  glm::vec3 translation{0.0f};
  glm::vec3 scale{1.0f};
  math::Quat rotation{};
};

// World matrix of a pose: scale, then rotate, then translate (math::affine_transformation).
inline glm::mat4 world_matrix(const Pose& p) {
  return math::affine_transformation(p.scale, p.rotation, p.translation);
}

}  // namespace qs::anim
