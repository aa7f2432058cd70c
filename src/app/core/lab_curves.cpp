#include "app/core/lab_curves.h"

#include <algorithm>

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

const LabCurves& LabCurvesCache::get(const anim::Clip& clip, std::uint64_t generation) {
  if (generation_ != generation) {
    curves_ = compute_lab_curves(clip);
    generation_ = generation;
  }
  return curves_;
}

}  // namespace qs::app
