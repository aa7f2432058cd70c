#include "anim/clip.h"

#include "anim/fast_trig.h"

#include <algorithm>
#include <cfloat>
#include <charconv>
#include <cmath>

namespace qs::anim {
namespace {

bool finite3(glm::vec3 v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}
bool bounded3(glm::vec3 v) {
  return std::fabs(v.x) <= kMaxMagnitude && std::fabs(v.y) <= kMaxMagnitude && std::fabs(v.z) <= kMaxMagnitude;
}

std::string key_name(std::size_t i) {
  return "keyframes[" + std::to_string(i) + "]";
}

// Shortest text that reads back to v: ostream's default 6 digits printed 1.0000001 <= 1 as "1 <= 1".
std::string num(float v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

Pose key_pose(const Keyframe& k) {
  return {k.translation, k.scale, k.rotation};
}

}  // namespace

Clip Clip::build(std::vector<Keyframe> keys, bool loop) {
  for (std::size_t i = 0; i < keys.size(); ++i) {
    Keyframe& k = keys[i];
    const std::string name = key_name(i);
    if (!std::isfinite(k.time)) throw ClipError(name + ".time: must be a finite number");
    if (i > 0 && !(k.time > keys[i - 1].time))
      throw ClipError(name + ".time: must be greater than " + key_name(i - 1) + ".time (" + num(k.time) +
                      " <= " + num(keys[i - 1].time) + ")");
    // A gap that overflows (−3e38 to 3e38) would make 1/Δt zero and (t − t0)·0 NaN.
    if (i > 0 && !std::isfinite(k.time - keys[i - 1].time))
      throw ClipError(name + ".time: too far from " + key_name(i - 1) + ".time (" + num(k.time) + " - " +
                      num(keys[i - 1].time) + " is beyond the float range)");
    // Denormal gaps (≲ 3e-39 s) would make the segment's 1/Δt infinite and every sample in it NaN.
    if (i > 0 && !std::isfinite(1.0f / (k.time - keys[i - 1].time)))
      throw ClipError(name + ".time: too close to " + key_name(i - 1) + ".time (" + num(k.time) + " - " +
                      num(keys[i - 1].time) + " is below the float range)");
    if (!finite3(k.translation)) throw ClipError(name + ".translation: must be finite");
    if (!bounded3(k.translation))
      throw ClipError(name + ".translation: every component must be within ±" + num(kMaxMagnitude) +
                      " (so that interpolation stays finite)");
    if (!finite3(k.scale) || !(k.scale.x > 0.0f && k.scale.y > 0.0f && k.scale.z > 0.0f))
      throw ClipError(name + ".scale: every component must be finite and greater than 0");
    if (!bounded3(k.scale))
      throw ClipError(name + ".scale: every component must be at most " + num(kMaxMagnitude) +
                      " (so that interpolation stays finite)");
    const float n = math::norm(k.rotation);
    if (!std::isfinite(n) || !(n > 0.0f))
      throw ClipError(name + ".rotation: must be a non-zero finite quaternion");
    // Keep rotations that are already unit to float precision bit-exact (normalizing again can move
    // them by an ulp), so a clip saved with %.9g and loaded back is identical (src/io round trip).
    if (std::fabs(n - 1.0f) > 4.0f * FLT_EPSILON) k.rotation = math::normalize(k.rotation);
  }

  Clip c;
  c.loop_ = loop;
  c.keys_ = std::move(keys);
  c.times_.reserve(c.keys_.size());
  for (const Keyframe& k : c.keys_) c.times_.push_back(k.time);
  if (c.keys_.size() >= 2) c.segments_.reserve(c.keys_.size() - 1);
  for (std::size_t i = 0; i + 1 < c.keys_.size(); ++i) {
    const Keyframe& k0 = c.keys_[i];
    const Keyframe& k1 = c.keys_[i + 1];
    Segment s;
    s.t0 = k0.time;
    s.inv_dt = 1.0f / (k1.time - k0.time);
    s.step = k0.interpolation == Interpolation::Step;
    // Shortest path, decided once here instead of per sample: q and −q are the same rotation.
    float d = math::dot(k0.rotation, k1.rotation);
    s.q1 = k1.rotation;
    if (d < 0.0f) {
      s.q1 = math::scale(s.q1, -1.0f);
      d = -d;
    }
    // Same θ as math::slerp: sin θ = ‖q1 − (q0·q1)q0‖, θ = atan2(sin θ, cos θ).
    const float sin_theta = math::norm(math::sub(s.q1, math::scale(k0.rotation, d)));
    s.theta = std::atan2(sin_theta, d);
    s.cos_theta = d;
    s.inv_sin_theta = sin_theta < 1e-3f ? 0.0f : 1.0f / sin_theta;
    c.segments_.push_back(s);
  }
  return c;
}

// Lerp for translation and scale, slerp for rotation, all with the segment's precomputed data.
Pose Clip::sample_segment(std::size_t i, float t) const {
  const Segment& s = segments_[i];
  const Keyframe& k0 = keys_[i];
  if (s.step) return key_pose(k0);
  const Keyframe& k1 = keys_[i + 1];
  const float u = (t - s.t0) * s.inv_dt;
  if (u <= 0.0f) return key_pose(k0);  // exact at the key's time
  Pose p;
  p.translation = k0.translation + u * (k1.translation - k0.translation);
  p.scale = k0.scale + u * (k1.scale - k0.scale);
  const math::Quat& q0 = k0.rotation;
  math::Quat q;
  if (s.inv_sin_theta == 0.0f) {
    q = math::add(q0, math::scale(math::sub(s.q1, q0), u));  // nlerp for nearly parallel keys
  } else {
    // One sin/cos pair instead of two sines: sin((1−u)θ) = sin θ·cos(uθ) − cos θ·sin(uθ).
    float su, cu;
    sin_cos_quarter(u * s.theta, su, cu);
    const float c1 = su * s.inv_sin_theta;
    const float c0 = cu - s.cos_theta * c1;
    q = math::add(math::scale(q0, c0), math::scale(s.q1, c1));
  }
  // Renormalize: slerp of unit inputs is unit up to rounding, nlerp is not; one rsqrt keeps both exact-unit.
  p.rotation = math::scale(q, 1.0f / std::sqrt(math::norm_squared(q)));
  return p;
}

Pose Clip::sample(float t) const {
  const std::size_t n = keys_.size();
  if (n == 0) return Pose{};
  if (!(t > times_.front())) return key_pose(keys_.front());  // also catches NaN
  if (t >= times_.back()) return key_pose(keys_.back());
  const std::size_t i =
      static_cast<std::size_t>(std::upper_bound(times_.begin(), times_.end(), t) - times_.begin()) - 1;
  return sample_segment(i, t);
}

Pose Sampler::sample(float t) {
  const std::span<const float> times = clip_->times();
  const std::size_t n = times.size();
  if (n == 0) return Pose{};
  if (!(t > times.front())) {
    cursor_ = 0;
    return key_pose(clip_->keys().front());
  }
  if (t >= times.back()) {
    cursor_ = n >= 2 ? n - 2 : 0;  // the last segment; a one-key clip has none (n − 2 would wrap)
    return key_pose(clip_->keys().back());
  }
  // Here n ≥ 2 and times[0] < t < times[n−1], so a segment i ≤ n − 2 with times[i] ≤ t < times[i+1] exists.
  std::size_t i = cursor_ < n - 1 ? cursor_ : 0;
  if (times[i] <= t && t < times[i + 1]) {
    // same segment: the common case at 60 Hz
  } else if (times[i] <= t && i + 2 < n && t < times[i + 2]) {
    i += 1;  // forward playback crossed one key
  } else {
    i = static_cast<std::size_t>(std::upper_bound(times.begin(), times.end(), t) - times.begin()) - 1;
  }
  cursor_ = i;
  return clip_->sample_segment(i, t);
}

}  // namespace qs::anim
