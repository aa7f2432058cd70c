// Tracks: one animated property (translation, rotation or scale) over time, with its own key times,
// values and per-segment interpolation — the shape of a glTF animation channel. Plain input data:
// Clip::build validates a set of three and precomputes what sampling needs.
#pragma once

#include <vector>

#include <glm/vec3.hpp>

#include "anim/keyframe.h"
#include "math/quat.h"

namespace qs::anim {

// Which property a track animates; also indexes Sampler's cursors.
enum class Path : unsigned char { Translation = 0, Rotation = 1, Scale = 2 };
const char* path_name(Path p);  // "translation", "rotation", "scale"

// Key i holds times[i] and values[i]; interpolation[i] says how the segment from key i to key i + 1 is
// interpolated (the last key's entry is unused). When any segment is CubicSpline, in_tangents and
// out_tangents hold one tangent per key (units of value per second, as in glTF); otherwise they are
// empty. A CubicSpline segment of length d = times[i+1] − times[i] at u = (t − times[i]) / d is
//   p(u) = (2u³ − 3u² + 1)·v[i] + (u³ − 2u² + u)·d·out[i] + (−2u³ + 3u²)·v[i+1] + (u³ − u²)·d·in[i+1]
// (glTF 2.0, Appendix C); a rotation's result is then normalized.
// A Cubic segment (tangents from the neighbours, see keyframe.h) needs no tangents here. Clip::build and
// Clip::from_tracks turn a translation or scale track's Cubic segments into CubicSpline ones with the
// Catmull-Rom tangents filled in, so a built clip's tracks() shows them as CubicSpline; a rotation
// track's Cubic segments stay Cubic (SQUAD), with the control quaternions kept by the clip.
template <typename T>
struct Track {
  std::vector<float> times;
  std::vector<T> values;
  std::vector<Interpolation> interpolation;
  std::vector<T> in_tangents, out_tangents;

  bool empty() const { return times.empty(); }
  std::size_t size() const { return times.size(); }
  bool has_cubic() const { return has(Interpolation::CubicSpline); }  // needs tangents
  bool has(Interpolation mode) const {
    for (std::size_t i = 0; i + 1 < interpolation.size(); ++i)
      if (interpolation[i] == mode) return true;
    return false;
  }
};

using Vec3Track = Track<glm::vec3>;
using QuatTrack = Track<math::Quat>;

// The three tracks of one animated node. An empty track leaves its property at the identity
// (translation 0, rotation identity, scale 1).
struct Tracks {
  Vec3Track translation;
  QuatTrack rotation;
  Vec3Track scale;
};

}  // namespace qs::anim
