// Clip::build: validation of keyframe lists and of tracks (the invariants that make every sample
// finite), and the per-segment data the sampler needs.
#include <algorithm>
#include <cfloat>
#include <cmath>
#include <string>
#include <utility>

#include <glm/vec3.hpp>

#include "anim/clip.h"
#include "base/format_number.h"

namespace qs::anim {
namespace {

bool finite3(glm::vec3 v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}
bool bounded3(glm::vec3 v, float limit = kMaxMagnitude) {
  return std::fabs(v.x) <= limit && std::fabs(v.y) <= limit && std::fabs(v.z) <= limit;
}
bool finite4(math::Quat q) {
  return std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z) && std::isfinite(q.w);
}
bool bounded4(math::Quat q, float limit) {
  return std::fabs(q.x) <= limit && std::fabs(q.y) <= limit && std::fabs(q.z) <= limit &&
         std::fabs(q.w) <= limit;
}

// Numbers in messages are the shortest text that reads back to them: ostream's default 6 digits
// printed 1.0000001 <= 1 as "1 <= 1".
using base::shortest;

// The time rules for element i of a time list; `name(i)` is how a message names time i.
template <typename Name>
void check_time(std::span<const float> times, std::size_t i, const Name& name) {
  const float t = times[i];
  if (!std::isfinite(t)) throw ClipError(name(i) + ": must be a finite number");
  if (i == 0) return;
  const float prev = times[i - 1];
  if (!(t > prev))
    throw ClipError(name(i) + ": must be greater than " + name(i - 1) + " (" + shortest(t) +
                    " <= " + shortest(prev) + ")");
  // A gap that overflows (−3e38 to 3e38) would make 1/Δt zero and (t − t0)·0 NaN.
  if (!std::isfinite(t - prev))
    throw ClipError(name(i) + ": too far from " + name(i - 1) + " (" + shortest(t) + " - " + shortest(prev) +
                    " is beyond the float range)");
  // Denormal gaps (≲ 3e-39 s) would make the segment's 1/Δt infinite and every sample in it NaN.
  if (!std::isfinite(1.0f / (t - prev)))
    throw ClipError(name(i) + ": too close to " + name(i - 1) + " (" + shortest(t) + " - " + shortest(prev) +
                    " is below the float range)");
}

void check_translation(glm::vec3 v, const std::string& name) {
  if (!finite3(v)) throw ClipError(name + ": must be finite");
  if (!bounded3(v))
    throw ClipError(name + ": every component must be within ±" + shortest(kMaxMagnitude) +
                    " (so that interpolation stays finite)");
}

void check_scale(glm::vec3 v, const std::string& name) {
  if (!finite3(v) || !(v.x > 0.0f && v.y > 0.0f && v.z > 0.0f))
    throw ClipError(name + ": every component must be finite and greater than 0");
  if (!bounded3(v))
    throw ClipError(name + ": every component must be at most " + shortest(kMaxMagnitude) +
                    " (so that interpolation stays finite)");
}

// Checks and normalizes. Rotations that are already unit to float precision stay bit-exact
// (normalizing again can move them by an ulp), so a clip saved with %.9g and loaded back is identical.
void check_rotation(math::Quat& q, const std::string& name) {
  const float n = math::norm(q);
  if (!std::isfinite(n) || !(n > 0.0f)) throw ClipError(name + ": must be a non-zero finite quaternion");
  if (std::fabs(n - 1.0f) > 4.0f * FLT_EPSILON) q = math::normalize(q);
}

void check_key(Keyframe& k, std::span<const float> times, std::size_t i) {
  const auto key_name = [](std::size_t j) { return "keyframes[" + std::to_string(j) + "]"; };
  check_time(times, i, [&](std::size_t j) { return key_name(j) + ".time"; });
  const std::string name = key_name(i);
  check_translation(k.translation, name + ".translation");
  check_scale(k.scale, name + ".scale");
  check_rotation(k.rotation, name + ".rotation");
  if (k.interpolation == Interpolation::CubicSpline)
    throw ClipError(name + ".interpolation: a cubic spline needs tangents, which keyframes do not have");
}

// Sizes and times of one track; `label` is "translation", "rotation" or "scale".
template <typename T>
void check_track_shape(const Track<T>& tr, const std::string& label) {
  const std::size_t n = tr.times.size();
  const auto size_error = [&](const char* what, std::size_t got) {
    throw ClipError(label + "." + what + ": has " + std::to_string(got) + " entries, expected " +
                    std::to_string(n) + " (one per key time)");
  };
  if (tr.values.size() != n) size_error("values", tr.values.size());
  if (tr.interpolation.size() != n) size_error("interpolation", tr.interpolation.size());
  const bool cubic = tr.has_cubic();
  if ((cubic || !tr.in_tangents.empty()) && tr.in_tangents.size() != n)
    size_error("in_tangents", tr.in_tangents.size());
  if ((cubic || !tr.out_tangents.empty()) && tr.out_tangents.size() != n)
    size_error("out_tangents", tr.out_tangents.size());
  for (std::size_t i = 0; i < n; ++i)
    check_time(tr.times, i, [&](std::size_t j) { return label + ".times[" + std::to_string(j) + "]"; });
}

// Cubic segments: segment length × tangent bounded, so that the Hermite sum (whose tangent weights are
// at most 4/27) stays finite.
template <typename T, typename Bounded>
void check_tangents(const Track<T>& tr, const std::string& label, const Bounded& bounded) {
  for (std::size_t i = 0; i + 1 < tr.size(); ++i) {
    if (tr.interpolation[i] != Interpolation::CubicSpline) continue;
    const float dt = tr.times[i + 1] - tr.times[i];
    const auto check = [&](const T& tangent, const char* which, std::size_t k) {
      if (!bounded(tangent, dt))
        throw ClipError(label + "." + which + "[" + std::to_string(k) +
                        "]: must be finite, and each component times the segment length (" + shortest(dt) +
                        " s) small enough to interpolate");
    };
    check(tr.out_tangents[i], "out_tangents", i);
    check(tr.in_tangents[i + 1], "in_tangents", i + 1);
  }
}

void check_tracks(Tracks& t) {
  check_track_shape(t.translation, "translation");
  check_track_shape(t.rotation, "rotation");
  check_track_shape(t.scale, "scale");
  const auto value = [](const std::string& label, std::size_t i) {
    return label + ".values[" + std::to_string(i) + "]";
  };
  for (std::size_t i = 0; i < t.translation.size(); ++i)
    check_translation(t.translation.values[i], value("translation", i));
  for (std::size_t i = 0; i < t.scale.size(); ++i) check_scale(t.scale.values[i], value("scale", i));
  for (std::size_t i = 0; i < t.rotation.size(); ++i)
    check_rotation(t.rotation.values[i], value("rotation", i));
  const auto vec3_ok = [](glm::vec3 m, float dt) {
    return finite3(m) && finite3(m * dt) && bounded3(m * dt);
  };
  const auto quat_ok = [](math::Quat m, float dt) {
    return finite4(m) && finite4(math::scale(m, dt)) && bounded4(math::scale(m, dt), kMaxRotationTangent);
  };
  check_tangents(t.translation, "translation", vec3_ok);
  check_tangents(t.scale, "scale", vec3_ok);
  check_tangents(t.rotation, "rotation", quat_ok);
}

Tracks tracks_from_keys(std::span<const Keyframe> keys) {
  Tracks t;
  for (auto* times : {&t.translation.times, &t.rotation.times, &t.scale.times}) times->reserve(keys.size());
  for (auto* in : {&t.translation.interpolation, &t.rotation.interpolation, &t.scale.interpolation})
    in->reserve(keys.size());
  t.translation.values.reserve(keys.size());
  t.rotation.values.reserve(keys.size());
  t.scale.values.reserve(keys.size());
  for (const Keyframe& k : keys) {
    for (auto* times : {&t.translation.times, &t.rotation.times, &t.scale.times}) times->push_back(k.time);
    for (auto* in : {&t.translation.interpolation, &t.rotation.interpolation, &t.scale.interpolation})
      in->push_back(k.interpolation);
    t.translation.values.push_back(k.translation);
    t.rotation.values.push_back(k.rotation);
    t.scale.values.push_back(k.scale);
  }
  return t;
}

// The keyframe form of tracks that share times and interpolation, with no cubic segment; else empty.
std::vector<Keyframe> keys_from_tracks(const Tracks& t) {
  const std::size_t n = t.translation.size();
  if (n == 0 || t.rotation.times != t.translation.times || t.scale.times != t.translation.times) return {};
  if (t.translation.has_cubic() || t.rotation.has_cubic() || t.scale.has_cubic()) return {};
  for (std::size_t i = 0; i + 1 < n; ++i)
    if (t.rotation.interpolation[i] != t.translation.interpolation[i] ||
        t.scale.interpolation[i] != t.translation.interpolation[i])
      return {};
  std::vector<Keyframe> keys(n);
  for (std::size_t i = 0; i < n; ++i)
    keys[i] = {t.translation.times[i], t.translation.values[i], t.scale.values[i], t.rotation.values[i],
               t.translation.interpolation[i]};
  return keys;
}

// The Catmull-Rom tangent at key i (value per second): (p_i+1 − p_i−1)/(t_i+1 − t_i−1), one-sided at
// the first and last key. In double: the difference of two keys within ±FLT_MAX/4 is exact enough, and
// only the quotient can leave the float range.
glm::vec3 catmull_rom_tangent(const Vec3Track& tr, std::size_t i) {
  const std::size_t a = i == 0 ? 0 : i - 1, b = i + 1 < tr.size() ? i + 1 : i;
  const glm::dvec3 dp = glm::dvec3(tr.values[b]) - glm::dvec3(tr.values[a]);
  return glm::vec3(dp / (double(tr.times[b]) - double(tr.times[a])));
}

// A translation or scale track's Cubic segments become CubicSpline segments with the Catmull-Rom
// tangents, bounded like explicit ones (check_tangents). `segment(i)` names segment i in a message.
template <typename Name>
void derive_tangents(Vec3Track& tr, const char* label, const Name& segment) {
  if (!tr.has(Interpolation::Cubic)) return;
  const std::size_t n = tr.size();
  tr.in_tangents.resize(n, glm::vec3(0.0f));  // one per key, as CubicSpline needs
  tr.out_tangents.resize(n, glm::vec3(0.0f));
  for (std::size_t i = 0; i + 1 < n; ++i) {
    if (tr.interpolation[i] != Interpolation::Cubic) continue;
    const float dt = tr.times[i + 1] - tr.times[i];
    const glm::vec3 out = catmull_rom_tangent(tr, i), in = catmull_rom_tangent(tr, i + 1);
    for (const glm::vec3& m : {out, in})
      if (!(finite3(m) && finite3(m * dt) && bounded3(m * dt)))
        throw ClipError(segment(i) + ": 'cubic': the " + label +
                            " tangent from the neighbouring keys (change per second) is too large to "
                            "interpolate: each component times the segment length (" +
                            shortest(dt) + " s) must be within ±" + shortest(kMaxMagnitude),
                        i);
    tr.out_tangents[i] = out;
    tr.in_tangents[i + 1] = in;
    tr.interpolation[i] = Interpolation::CubicSpline;
  }
}

template <typename Name>
void derive_all_tangents(Tracks& t, const Name& segment) {
  derive_tangents(t.translation, "translation", [&](std::size_t i) { return segment("translation", i); });
  derive_tangents(t.scale, "scale", [&](std::size_t i) { return segment("scale", i); });
}

Clip::Slerp slerp_segment(math::Quat q0, math::Quat q1) {
  Clip::Slerp s;
  // Shortest path, decided once here instead of per sample: q and −q are the same rotation.
  float d = math::dot(q0, q1);
  if (d < 0.0f) {
    s.sign = -1.0f;
    q1 = math::scale(q1, -1.0f);
    d = -d;
  }
  // Same θ as math::slerp: sin θ = ‖q1 − (q0·q1)q0‖, θ = atan2(sin θ, cos θ).
  const float sin_theta = math::norm(math::sub(q1, math::scale(q0, d)));
  s.theta = std::atan2(sin_theta, d);
  s.cos_theta = d;
  s.inv_sin_theta = sin_theta < 1e-3f ? 0.0f : 1.0f / sin_theta;
  return s;
}

// Slerp data from a to b along the arc as given (a squad's control pair): no flip, θ ∈ [0, π].
Clip::Slerp arc_data(math::Quat a, math::Quat b) {
  Clip::Slerp s;
  const float d = math::dot(a, b);
  const float sin_theta = math::norm(math::sub(b, math::scale(a, d)));
  s.theta = std::atan2(sin_theta, d);
  s.cos_theta = d;
  s.inv_sin_theta = sin_theta < 1e-3f ? 0.0f : 1.0f / sin_theta;
  return s;
}

// The Squad data of every segment of a rotation track with a Cubic segment (else none).
std::vector<Clip::Squad> squad_data(const QuatTrack& r, const std::vector<Clip::Slerp>& slerp) {
  if (!r.has(Interpolation::Cubic)) return {};
  const std::size_t n = r.size();
  std::vector<math::Quat> s(r.values);  // s = q at the first and last key
  for (std::size_t i = 1; i + 1 < n; ++i)
    s[i] = math::squad_control(r.values[i - 1], r.values[i], r.values[i + 1], r.times[i] - r.times[i - 1],
                               r.times[i + 1] - r.times[i]);
  std::vector<Clip::Squad> out(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    out[i].s0 = s[i];
    out[i].s1 = math::scale(s[i + 1], slerp[i].sign);  // into q_i's hemisphere, with q_i+1
    out[i].controls = arc_data(out[i].s0, out[i].s1);
  }
  return out;
}

std::vector<float> inverse_gaps(const std::vector<float>& times) {
  std::vector<float> inv;
  if (times.size() >= 2) inv.reserve(times.size() - 1);
  for (std::size_t i = 0; i + 1 < times.size(); ++i) inv.push_back(1.0f / (times[i + 1] - times[i]));
  return inv;
}

}  // namespace

Clip Clip::build(std::vector<Keyframe> keys, bool loop) {
  std::vector<float> times;
  times.reserve(keys.size());
  for (std::size_t i = 0; i < keys.size(); ++i) {
    times.push_back(keys[i].time);
    check_key(keys[i], times, i);
  }
  Clip c;
  c.loop_ = loop;
  c.tracks_ = tracks_from_keys(keys);
  derive_all_tangents(c.tracks_, [](const char*, std::size_t i) {
    return "keyframes[" + std::to_string(i) + "].interpolation";
  });
  c.keys_ = std::move(keys);
  c.precompute();
  return c;
}

Clip Clip::from_tracks(Tracks tracks, bool loop) {
  check_tracks(tracks);
  derive_all_tangents(tracks, [](const char* label, std::size_t i) {
    return std::string(label) + ".interpolation[" + std::to_string(i) + "]";
  });
  Clip c;
  c.loop_ = loop;
  c.keys_ = keys_from_tracks(tracks);
  c.tracks_ = std::move(tracks);
  c.precompute();
  return c;
}

void Clip::precompute() {
  inv_dt_[0] = inverse_gaps(tracks_.translation.times);
  inv_dt_[1] = inverse_gaps(tracks_.rotation.times);
  inv_dt_[2] = inverse_gaps(tracks_.scale.times);
  const std::vector<math::Quat>& q = tracks_.rotation.values;
  slerp_.clear();
  if (q.size() >= 2) slerp_.reserve(q.size() - 1);
  for (std::size_t i = 0; i + 1 < q.size(); ++i) slerp_.push_back(slerp_segment(q[i], q[i + 1]));
  squad_ = squad_data(tracks_.rotation, slerp_);
  plain_keys_ = !keys_.empty() && squad_.empty();  // a keyframe clip's Cubic shows in its rotation track
  merged_times_.clear();
  const std::vector<float>& tt = tracks_.translation.times;
  shared_times_ = !tt.empty() && tracks_.rotation.times == tt && tracks_.scale.times == tt;
  if (tracks_.rotation.times == tt && tracks_.scale.times == tt) return;
  for (const std::vector<float>* times :
       {&tt, &std::as_const(tracks_.rotation.times), &std::as_const(tracks_.scale.times)})
    merged_times_.insert(merged_times_.end(), times->begin(), times->end());
  std::sort(merged_times_.begin(), merged_times_.end());
  merged_times_.erase(std::unique(merged_times_.begin(), merged_times_.end()), merged_times_.end());
  merged_times_.shrink_to_fit();
}

}  // namespace qs::anim
