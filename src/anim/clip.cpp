// Sampling: per track, find the segment (cursor first, then binary search) and interpolate it with the
// data build() precomputed (clip_build.cpp).
#include "anim/clip.h"

#include <algorithm>
#include <cmath>

#include "math/fast_trig.h"

namespace qs::anim {
namespace {

// The segment i with times[i] ≤ t < times[i+1], for times[0] < t < times[n−1] (so n ≥ 2): the cursor's
// segment or the next one (forward playback), else a binary search.
[[gnu::always_inline]] inline std::size_t find_segment(const std::vector<float>& times, std::size_t cursor,
                                                       float t) {
  const std::size_t n = times.size();
  std::size_t i = cursor < n - 1 ? cursor : 0;
  if (times[i] <= t && t < times[i + 1]) return i;                   // same segment: the common case at 60 Hz
  if (times[i] <= t && i + 2 < n && t < times[i + 2]) return i + 1;  // forward playback crossed one key
  return static_cast<std::size_t>(std::upper_bound(times.begin(), times.end(), t) - times.begin()) - 1;
}

// glTF's cubic Hermite (track.h) with tangents already scaled by the segment length.
template <typename V>
V hermite(const V& v0, const V& m0, const V& v1, const V& m1, float u) {
  const float u2 = u * u, u3 = u2 * u;
  return v0 * (2 * u3 - 3 * u2 + 1) + m0 * (u3 - 2 * u2 + u) + v1 * (-2 * u3 + 3 * u2) + m1 * (u3 - u2);
}

struct Q4 {  // math::Quat with the operators hermite() needs
  math::Quat q;
  Q4 operator*(float s) const { return {math::scale(q, s)}; }
  Q4 operator+(const Q4& o) const { return {math::add(q, o.q)}; }
};

// Translation or scale in segment i at u = (t − times[i]) / (times[i+1] − times[i]).
[[gnu::always_inline]] inline glm::vec3 segment_vec3(const Vec3Track& tr, std::size_t i, float u) {
  const glm::vec3& v0 = tr.values[i];
  const Interpolation mode = tr.interpolation[i];
  if (mode == Interpolation::Step || u <= 0.0f) return v0;  // u ≤ 0: exact at the key's time
  const glm::vec3& v1 = tr.values[i + 1];
  if (mode == Interpolation::Linear) return v0 + u * (v1 - v0);
  const float dt = tr.times[i + 1] - tr.times[i];
  return hermite(v0, tr.out_tangents[i] * dt, v1, tr.in_tangents[i + 1] * dt, u);
}

// Slerp with the segment's precomputed data, not normalized: unit up to rounding (nlerp, for nearly
// parallel keys, within 1.3e-7 of it).
[[gnu::always_inline]] inline math::Quat slerp_raw(math::Quat q0, math::Quat q1, const Clip::Slerp& s,
                                                   float u) {
  q1 = math::scale(q1, s.sign);
  if (s.inv_sin_theta == 0.0f) return math::add(q0, math::scale(math::sub(q1, q0), u));
  // One sin/cos pair instead of two sines: sin((1−u)θ) = sin θ·cos(uθ) − cos θ·sin(uθ).
  float su, cu;
  math::sin_cos_quarter(u * s.theta, su, cu);
  const float c1 = su * s.inv_sin_theta;
  const float c0 = cu - s.cos_theta * c1;
  return math::add(math::scale(q0, c0), math::scale(q1, c1));
}

// slerp_raw, then one rsqrt: slerp of unit inputs is unit up to rounding, nlerp is not, and this keeps
// both exact-unit.
[[gnu::always_inline]] inline math::Quat slerp_segment(math::Quat q0, math::Quat q1, const Clip::Slerp& s,
                                                       float u) {
  const math::Quat q = slerp_raw(q0, q1, s, u);
  return math::scale(q, 1.0f / std::sqrt(math::norm_squared(q)));
}

// q / ‖q‖, or `fallback` for a sum of (near) zero length, which has no direction.
inline math::Quat normalized_or(math::Quat q, math::Quat fallback) {
  const float n2 = math::norm_squared(q);
  return n2 > 1e-30f ? math::scale(q, 1.0f / std::sqrt(n2)) : fallback;
}

// Slerp from a to b along the arc as given (θ ∈ [0, π], no flip) with precomputed data, not
// normalized: sin and cos of uθ ∈ [0, π] from those of uθ/2, which sin_cos_quarter covers.
inline math::Quat arc_raw(math::Quat a, math::Quat b, const Clip::Slerp& s, float u) {
  if (s.inv_sin_theta == 0.0f) return math::add(a, math::scale(math::sub(b, a), u));
  float sh, ch;
  math::sin_cos_quarter(0.5f * u * s.theta, sh, ch);
  const float su = 2.0f * sh * ch, cu = ch * ch - sh * sh;
  const float c1 = su * s.inv_sin_theta;
  return math::add(math::scale(a, cu - s.cos_theta * c1), math::scale(b, c1));
}

// The outer slerp of squad, from a towards b by h = 2u(1 − u) ∈ [0, 1/2]: θ ∈ [0, π] (no flip, as
// Shoemake's squad: a flip would break continuity), so hθ ≤ π/2. a and b are unit up to rounding (the
// inner slerps are not normalized: the result is, once).
inline math::Quat squad_outer(math::Quat a, math::Quat b, float h) {
  const float d = math::dot(a, b);
  const float sin_theta = math::norm(math::sub(b, math::scale(a, d)));
  if (sin_theta < 1e-3f)  // nearly parallel: nlerp (nearly antipodal cannot occur, see Clip::Squad)
    return normalized_or(math::add(a, math::scale(math::sub(b, a), h)), a);
  float sh, ch;
  math::sin_cos_quarter(h * std::atan2(sin_theta, d), sh, ch);
  const float c1 = sh / sin_theta;
  return normalized_or(math::add(math::scale(a, ch - d * c1), math::scale(b, c1)), a);
}

// SQUAD in segment i: squad(q0, q1, s0, s1, u) = slerp(slerp(q0, q1, u), slerp(s0, s1, u), 2u(1 − u)).
inline math::Quat squad_segment(math::Quat q0, math::Quat q1, const Clip::Slerp& s, const Clip::Squad& c,
                                float u) {
  const math::Quat a = slerp_raw(q0, q1, s, u);
  const math::Quat b = arc_raw(c.s0, c.s1, c.controls, u);
  return squad_outer(a, b, 2.0f * u * (1.0f - u));
}

// Rotation in segment i: slerp, step, SQUAD or the cubic Hermite normalized (no shortest-path flip
// there, as in glTF). A Hermite sum of (near) zero length has no direction: the start key is used.
[[gnu::always_inline]] inline math::Quat segment_rotation(const QuatTrack& tr,
                                                          const std::vector<Clip::Slerp>& slerp,
                                                          const std::vector<Clip::Squad>& squad,
                                                          std::size_t i, float u) {
  const math::Quat& q0 = tr.values[i];
  const Interpolation mode = tr.interpolation[i];
  if (mode == Interpolation::Step || u <= 0.0f) return q0;  // u ≤ 0: exact at the key's time
  if (mode == Interpolation::Linear) return slerp_segment(q0, tr.values[i + 1], slerp[i], u);
  if (mode == Interpolation::Cubic) return squad_segment(q0, tr.values[i + 1], slerp[i], squad[i], u);
  const float dt = tr.times[i + 1] - tr.times[i];
  const math::Quat q = hermite(Q4{q0}, Q4{math::scale(tr.out_tangents[i], dt)}, Q4{tr.values[i + 1]},
                               Q4{math::scale(tr.in_tangents[i + 1], dt)}, u)
                           .q;
  return normalized_or(q, q0);
}

// One track at t: `identity` when it has no key, its first/last value outside its keys (also for NaN),
// else the segment's interpolation. Updates the track's cursor.
template <typename T, typename Segment>
T sample_track(const Track<T>& tr, const std::vector<float>& inv_dt, std::size_t& cursor, float t,
               const T& identity, const Segment& segment) {
  const std::size_t n = tr.times.size();
  if (n == 0) return identity;
  if (!(t > tr.times.front())) {
    cursor = 0;
    return tr.values.front();
  }
  if (t >= tr.times.back()) {
    cursor = n >= 2 ? n - 2 : 0;  // the last segment; a one-key track has none (n − 2 would wrap)
    return tr.values.back();
  }
  cursor = find_segment(tr.times, cursor, t);
  return segment(cursor, (t - tr.times[cursor]) * inv_dt[cursor]);
}

}  // namespace

// Tracks that share one time list (every keyframe clip) share one search: same result, a third of it.
Pose Clip::sample_shared(float t, std::array<std::size_t, 3>& cursors) const {
  const std::vector<float>& times = tracks_.translation.times;
  const std::size_t n = times.size();
  std::size_t i;
  if (!(t > times.front())) {  // also catches NaN
    cursors = {0, 0, 0};
    return {tracks_.translation.values.front(), tracks_.scale.values.front(),
            tracks_.rotation.values.front()};
  }
  if (t >= times.back()) {
    i = n >= 2 ? n - 2 : 0;
    cursors = {i, i, i};
    return {tracks_.translation.values.back(), tracks_.scale.values.back(), tracks_.rotation.values.back()};
  }
  i = find_segment(times, cursors[0], t);
  cursors = {i, i, i};
  const float u = (t - times[i]) * inv_dt_[0][i];
  if (!plain_keys_)  // shared times, but modes differ per track or a segment is cubic
    return {segment_vec3(tracks_.translation, i, u), segment_vec3(tracks_.scale, i, u),
            segment_rotation(tracks_.rotation, slerp_, squad_, i, u)};
  // Keyframe form: one mode per segment for all three tracks, Linear or Step.
  const Vec3Track &tr = tracks_.translation, &sc = tracks_.scale;
  const QuatTrack& ro = tracks_.rotation;
  if (tr.interpolation[i] == Interpolation::Step || u <= 0.0f)
    return {tr.values[i], sc.values[i], ro.values[i]};
  return {tr.values[i] + u * (tr.values[i + 1] - tr.values[i]),
          sc.values[i] + u * (sc.values[i + 1] - sc.values[i]),
          slerp_segment(ro.values[i], ro.values[i + 1], slerp_[i], u)};
}

Pose Clip::sample(float t, std::array<std::size_t, 3>& cursors) const {
  if (shared_times_) return sample_shared(t, cursors);
  Pose p;
  p.translation =
      sample_track(tracks_.translation, inv_dt_[0], cursors[0], t, glm::vec3(0.0f),
                   [&](std::size_t i, float u) { return segment_vec3(tracks_.translation, i, u); });
  p.rotation = sample_track(
      tracks_.rotation, inv_dt_[1], cursors[1], t, math::identity(),
      [&](std::size_t i, float u) { return segment_rotation(tracks_.rotation, slerp_, squad_, i, u); });
  p.scale = sample_track(tracks_.scale, inv_dt_[2], cursors[2], t, glm::vec3(1.0f),
                         [&](std::size_t i, float u) { return segment_vec3(tracks_.scale, i, u); });
  return p;
}

Pose Clip::sample(float t) const {
  std::array<std::size_t, 3> cursors{};
  return sample(t, cursors);
}

const char* path_name(Path p) {
  switch (p) {
    case Path::Translation:
      return "translation";
    case Path::Rotation:
      return "rotation";
    case Path::Scale:
      return "scale";
  }
  return "?";
}

}  // namespace qs::anim
