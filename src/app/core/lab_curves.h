// The interpolation lab's plots as data: for every method, the angular speed |ω(t)| and the skull's
// forward axis at evenly spaced times over the whole clip. Computed once per clip (when it is loaded,
// reloaded or edited), never per frame; the overlay draws the selected methods' curves from it.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "anim/clip.h"
#include "anim/compare.h"

namespace qs::app {

// Samples per curve: about 2 px per sample in the overlay's plot, and fine enough that a 2 s segment
// of the shipped clip has 100 points.
inline constexpr std::size_t kLabSamples = 401;

struct LabCurve {
  std::vector<float> speed;        // |ω| in rad/s at LabCurves::times (anim::angular_speed)
  std::vector<glm::vec3> forward;  // unit forward axis at the same times (anim::forward_axis)
  float max_speed = 0.0f;
};

struct LabCurves {
  std::vector<float> times;  // `samples` times from the clip's start to its end, both included
  std::array<LabCurve, anim::kAllMethods.size()> curves;  // in kAllMethods order
  const LabCurve& of(anim::Method m) const { return curves[static_cast<std::size_t>(m)]; }
};

// `samples` >= 2; an empty or zero-length clip gives `samples` copies of its one time.
LabCurves compute_lab_curves(const anim::Clip& clip, std::size_t samples = kLabSamples);

// The speed plot's vertical range: up to the fastest of `methods`, but at most 3x slerp's peak (matrix
// lerp's spike where its matrix nearly collapses would flatten every other curve), plus 10 %; 1 when all
// are still.
float speed_plot_top(const LabCurves& curves, std::span<const anim::Method> methods);
// The step of the plot's ticks over [0, range]: 1, 2 or 5 times a power of ten, the smallest that gives
// at most `max_ticks` steps (range <= 0: 1).
float tick_step(float range, int max_ticks);

// The curves of the clip that plays, recomputed only when its generation (LiveKeyframes::generation:
// a reload or an edit) differs from the one they were computed for.
class LabCurvesCache {
 public:
  const LabCurves& get(const anim::Clip& clip, std::uint64_t generation);

 private:
  LabCurves curves_;
  std::optional<std::uint64_t> generation_;
};

}  // namespace qs::app
