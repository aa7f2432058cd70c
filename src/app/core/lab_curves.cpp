#include "app/core/lab_curves.h"

#include <algorithm>
#include <cmath>

namespace qs::app {

LabCurves compute_lab_curves(const anim::Clip& clip, std::size_t samples) {
  samples = std::max<std::size_t>(samples, 2);
  LabCurves out;
  const float t0 = clip.start_time(), t1 = clip.end_time();
  for (std::size_t i = 0; i < samples; ++i) {
    // The last sample is the end time exactly, not t0 + (t1 - t0) rounded.
    const float u = static_cast<float>(i) / static_cast<float>(samples - 1);
    out.times.push_back(i + 1 == samples ? t1 : t0 + (t1 - t0) * u);
  }
  for (anim::Method m : anim::kAllMethods) {
    LabCurve& c = out.curves[static_cast<std::size_t>(m)];
    for (float t : out.times) {
      c.speed.push_back(anim::angular_speed(clip, m, t));
      c.forward.push_back(anim::forward_axis(clip, m, t));
      c.max_speed = std::max(c.max_speed, c.speed.back());
    }
  }
  return out;
}

float speed_plot_top(const LabCurves& curves, std::span<const anim::Method> methods) {
  float top = 0.0f;
  for (anim::Method m : methods) top = std::max(top, curves.of(m).max_speed);
  const float slerp_peak = curves.of(anim::Method::Slerp).max_speed;
  if (slerp_peak > 0.0f) top = std::min(top, 3.0f * slerp_peak);
  return top > 0.0f ? top * 1.1f : 1.0f;
}

float tick_step(float range, int max_ticks) {
  if (!(range > 0.0f) || max_ticks < 1) return 1.0f;
  const float raw = range / static_cast<float>(max_ticks);
  const float decade = std::pow(10.0f, std::floor(std::log10(raw)));
  for (const float f : {1.0f, 2.0f, 5.0f, 10.0f})
    if (f * decade >= raw) return f * decade;
  return 10.0f * decade;
}

const LabCurves& LabCurvesCache::get(const anim::Clip& clip, std::uint64_t generation) {
  if (generation_ != generation) {
    curves_ = compute_lab_curves(clip);
    generation_ = generation;
  }
  return curves_;
}

}  // namespace qs::app
