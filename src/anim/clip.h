// Clip: validated animation data, built once (ozz-animation's split of "built" data from the sampler):
// three tracks — translation, rotation, scale — each with its own key times and per-segment
// interpolation (track.h), plus the runtime Sampler with one cursor per track.
#pragma once

#include <array>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "anim/keyframe.h"
#include "anim/track.h"

namespace qs::anim {

// Thrown by Clip::build for data that breaks an invariant; what() names the key, e.g.
// "keyframes[2].time: must be greater than keyframes[1].time (4 <= 4)" or
// "rotation.times[3]: must be greater than rotation.times[2] (1 <= 1)".
struct ClipError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
  ClipError(const std::string& what, std::size_t entry) : std::invalid_argument(what), index(entry) {}
  // For a cubic segment whose tangent is out of range: the i of "keyframes[i].interpolation" (build) or
  // "TRACK.interpolation[i]" (from_tracks) that what() names, so a reader can point at that value.
  std::optional<std::size_t> index;
};

class Clip {
 public:
  Clip() = default;  // the empty clip: samples to the identity pose

  // A keyframe list (the JSON format): three tracks sharing the keys' times and interpolation.
  // Requirements: finite values, times strictly increasing with finite gaps, scale components > 0,
  // translation and scale components within ±kMaxMagnitude, rotations non-zero (they are normalized
  // here), no CubicSpline (keys have no tangents). 0, 1 and 2+ keys are all valid. A Cubic segment's
  // translation and scale follow the Catmull-Rom spline m_i = (p_i+1 − p_i−1)/(t_i+1 − t_i−1) (one-sided
  // (p_1 − p_0)/(t_1 − t_0) and (p_n−1 − p_n−2)/(t_n−1 − t_n−2) at the ends), each component of a
  // tangent times its segment's length within ±kMaxMagnitude; its rotation is SQUAD with the
  // time-weighted controls of math::squad_control (s = q at the first and last key).
  static Clip build(std::vector<Keyframe> keys, bool loop = true);
  // Independent tracks (glTF channels). Each track must satisfy the rules above for its own keys and
  // have one interpolation entry per key; a track with a CubicSpline segment needs one in- and one
  // out-tangent per key, finite, with every component of (segment length × tangent) within
  // ±kMaxMagnitude (±kMaxRotationTangent for rotations). Empty tracks leave their property at the
  // identity. Cubic segments (no tangents needed) follow the same rules as in build().
  static Clip from_tracks(Tracks tracks, bool loop = true);
  // Either way a built clip samples to finite poses and world matrices at every time.

  // The clip as keyframes: every clip built from keys, and a track clip whose three tracks share their
  // times and interpolation and have no cubic segment. Empty for any other clip (see tracks()).
  std::span<const Keyframe> keys() const { return keys_; }
  const Tracks& tracks() const { return tracks_; }
  bool empty() const { return times().empty(); }
  // Key count: keys().size() for a keyframe clip, else the number of distinct key times (times()).
  std::size_t size() const { return keys_.empty() ? times().size() : keys_.size(); }
  bool loop() const { return loop_; }
  float start_time() const { return empty() ? 0.0f : times().front(); }
  float end_time() const { return empty() ? 0.0f : times().back(); }
  float duration() const { return end_time() - start_time(); }
  // Every key time of any track, ascending, each once.
  std::span<const float> times() const {
    return merged_times_.empty() ? tracks_.translation.times : merged_times_;
  }

  // Stateless sample: O(log n) key lookup per track. Each track clamps before its first / after its
  // last key; at a key's time it returns that key's value exactly.
  Pose sample(float t) const;

  // Per-segment data precomputed by build() for a rotation track's slerp: no branches on signs, no acos.
  struct Slerp {
    float sign = 1.0f;           // −1 when dot(q0, q1) < 0: use −q1 (shortest path)
    float theta = 0.0f;          // acos(|dot(q0, q1)|) ∈ [0, π/2]
    float cos_theta = 1.0f;      // |dot(q0, q1)|
    float inv_sin_theta = 0.0f;  // 1/sin θ, or 0 when the keys are nearly parallel (use nlerp)
  };

  // Per-segment data precomputed for a rotation track's Cubic (SQUAD) segment i from q_i to q_i+1:
  // squad(q_i, sign·q_i+1, s0, s1, u), its two inner slerps with the segment's Slerp and `controls`.
  struct Squad {
    math::Quat s0{}, s1{};  // s_i and sign·s_i+1 (math::squad_control), in q_i's hemisphere
    Slerp controls;         // from s0 to s1 along the arc as given: sign 1, θ ∈ [0, π]
  };

  // Samples every track with a cursor each (Path order), updating them: the Sampler's core.
  Pose sample(float t, std::array<std::size_t, 3>& cursors) const;

 private:
  void precompute();
  Pose sample_shared(float t, std::array<std::size_t, 3>& cursors) const;

  Tracks tracks_;
  std::vector<Keyframe> keys_;
  std::vector<float> merged_times_;           // empty when every track has the translation track's times
  std::array<std::vector<float>, 3> inv_dt_;  // per track (Path order), per segment: 1/(t1 − t0)
  std::vector<Slerp> slerp_;                  // per rotation segment
  std::vector<Squad> squad_;                  // per rotation segment when any is Cubic, else empty
  bool shared_times_ = false;                 // all three tracks have the same non-empty time list
  bool plain_keys_ = false;                   // a keyframe clip with only Linear and Step segments
  bool loop_ = true;
};

// Largest |component| of (segment length × rotation tangent) in a cubic rotation track: the Hermite
// sum stays far from overflow when squared for the normalization (real tangents are below 100).
inline constexpr float kMaxRotationTangent = 1e15f;

// Runtime sampler with a cached cursor per track: amortized O(1) for forward playback (each track steps
// to its next segment or two), O(log n) binary search for any other seek. One per playing instance;
// the clip must outlive it.
class Sampler {
 public:
  explicit Sampler(const Clip& clip) : clip_(&clip) {}
  Pose sample(float t) { return clip_->sample(t, cursors_); }
  glm::mat4 sample_world(float t) { return world_matrix(sample(t)); }
  // The segment the last sample used in the track `p` (0 before the first key).
  std::size_t cursor(Path p = Path::Translation) const { return cursors_[static_cast<std::size_t>(p)]; }

 private:
  const Clip* clip_;
  std::array<std::size_t, 3> cursors_{};
};

// The lecture's QuatApp::DefineSkullAnimation clip, key for key (also shipped as
// assets/animations/skull.json).
Clip default_clip();

}  // namespace qs::anim
