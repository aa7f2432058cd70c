// Tracks that use what glTF animation adds to keyframe lists, for the import and export tests: a
// CUBICSPLINE translation and rotation with explicit tangents, a STEP scale, each track with its own
// key times.
#pragma once

#include <glm/vec3.hpp>

#include "anim/track.h"
#include "math/quat.h"

namespace qs::test {

inline anim::Tracks cubic_tracks() {
  anim::Tracks t;
  t.translation.times = {0.5f, 1.25f, 4.0f};
  t.translation.values = {{1, 2, 3}, {-1, 0, 2}, {0, 4, -1}};
  t.translation.in_tangents = {{0, 1, 0}, {2, 0, 0}, {0, 0, 3}};
  t.translation.out_tangents = {{1, 0, 0}, {0, -2, 0}, {0, 0, 0}};
  t.translation.interpolation.assign(3, anim::Interpolation::CubicSpline);
  t.rotation.times = {0, 2};
  t.rotation.values = {math::identity(), math::from_axis_angle({0, 1, 1}, 2)};
  t.rotation.in_tangents = {{0, 0, 0, 0}, {0.1f, 0.2f, -0.3f, 0}};
  t.rotation.out_tangents = {{0.5f, 0, 0, 0}, {0, 0, 0, 0}};
  t.rotation.interpolation.assign(2, anim::Interpolation::CubicSpline);
  t.scale.times = {1, 2, 3, 5};
  t.scale.values = {glm::vec3(1), glm::vec3(2), glm::vec3(0.5f), glm::vec3(1, 2, 3)};
  t.scale.interpolation.assign(4, anim::Interpolation::Step);
  return t;
}

}  // namespace qs::test
