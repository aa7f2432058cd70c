// Clip: validated keyframe data, built once (ozz-animation's split of "built" data from the sampler).
#pragma once

#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "anim/keyframe.h"

namespace qs::anim {

// Thrown by Clip::build for keys that break an invariant; what() names the key, e.g.
// "keyframes[2].time: must be greater than keyframes[1].time (4 <= 4)".
struct ClipError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

class Clip {
 public:
  Clip() = default;  // the empty clip: samples to the identity pose

  // Validates and precomputes. Requirements: finite values, times strictly increasing with finite
  // gaps, scale components > 0, translation and scale components within ±kMaxMagnitude, rotations
  // non-zero (they are normalized here). 0, 1 and 2+ keys are all valid. A built clip samples to
  // finite poses and world matrices at every time.
  static Clip build(std::vector<Keyframe> keys, bool loop = true);

  std::span<const Keyframe> keys() const { return keys_; }
  bool empty() const { return keys_.empty(); }
  std::size_t size() const { return keys_.size(); }
  bool loop() const { return loop_; }
  float start_time() const { return keys_.empty() ? 0.0f : keys_.front().time; }
  float end_time() const { return keys_.empty() ? 0.0f : keys_.back().time; }
  float duration() const { return end_time() - start_time(); }

  // Stateless sample: O(log n) key lookup. Clamps before the first / after the last key; at a key's
  // time it returns that key's values exactly.
  Pose sample(float t) const;

  // Per-segment data precomputed by build() so sampling needs no branches on signs and no acos.
  struct Segment {
    float t0 = 0.0f, inv_dt = 0.0f;  // segment start time and 1/(t1 − t0)
    math::Quat q1{};                 // end rotation, negated if needed so dot(q0, q1) ≥ 0 (shortest path)
    float theta = 0.0f;              // acos(dot(q0, q1)) ∈ [0, π/2]
    float cos_theta = 1.0f;          // dot(q0, q1) ≥ 0
    float inv_sin_theta = 0.0f;      // 1/sin θ, or 0 when the keys are nearly parallel (use nlerp)
    bool step = false;               // Interpolation::Step: hold key i until t1
  };
  std::span<const Segment> segments() const { return segments_; }
  std::span<const float> times() const { return times_; }

  // Pose in segment i (times[i] ≤ t < times[i+1]).
  Pose sample_segment(std::size_t i, float t) const;

 private:
  std::vector<Keyframe> keys_;
  std::vector<float> times_;  // keys_[i].time, contiguous for the key search
  std::vector<Segment> segments_;
  bool loop_ = true;
};

// Runtime sampler with a cached cursor: amortized O(1) for forward playback (it steps to the next
// segment or two), O(log n) binary search for any other seek. One per playing instance.
class Sampler {
 public:
  explicit Sampler(const Clip& clip) : clip_(&clip) {}
  Pose sample(float t);
  glm::mat4 sample_world(float t) { return world_matrix(sample(t)); }
  std::size_t cursor() const { return cursor_; }

 private:
  const Clip* clip_;
  std::size_t cursor_ = 0;
};

// The lecture's QuatApp::DefineSkullAnimation clip, key for key (also shipped as
// assets/animations/skull.json).
Clip default_clip();

}  // namespace qs::anim
