// The one conversion between glTF's axes and the book's, for animation data.
//
// glTF 2.0 is right-handed: +X right, +Y up, +Z toward the viewer. The book's scene (and quatskull's) is
// left-handed: +X right, +Y up, +Z away from the viewer (the default camera looks along +Z). The change
// of basis is the mirror M = diag(1, 1, −1), its own inverse, so the same function converts either way:
//   translation (x, y, z)    → (x, y, −z)       M·t
//   rotation    (x, y, z, w) → (−x, −y, z, w)   M·R·M: a rotation by θ about axis a becomes a rotation by
//                                               −θ about M·a, i.e. vector part −M·(x, y, z)
//   scale       unchanged                       M·S·M = S for a diagonal S
// and the same on cubic-spline tangents (the map is linear). A node matrix W becomes M·W·M, so something
// moving toward the viewer in Blender (+Z in glTF) moves toward the camera here (−Z).
#pragma once

#include "anim/track.h"

namespace qs::anim {

Tracks switch_handedness(Tracks tracks);

}  // namespace qs::anim
