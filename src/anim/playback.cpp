#include "anim/playback.h"

#include <algorithm>
#include <cmath>

namespace qs::anim {

float wrap_time(double t, float start, float end, bool loop) {
  const double len = double(end) - double(start);
  if (!(len > 0.0) || !std::isfinite(t)) return start;
  if (!loop) return static_cast<float>(std::clamp(t, double(start), double(end)));
  double r = std::fmod(t - start, len);
  if (r < 0.0) r += len;
  const float wrapped = static_cast<float>(start + r);
  return wrapped >= end ? start : wrapped;  // rounding can land exactly on end; end ≡ start in a loop
}

void PlaybackClock::advance(double dt) {
  if (paused_) return;
  time_ = wrap_time(time_ + dt * speed_, start_, end_, loop_);
}

float fixed_step_time(std::int64_t frame, double dt, float start, float end, bool loop) {
  return wrap_time(double(start) + double(frame) * dt, start, end, loop);
}

}  // namespace qs::anim
