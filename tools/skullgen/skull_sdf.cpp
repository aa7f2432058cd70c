#include "skull_sdf.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <glm/geometric.hpp>

#include "sdf.h"
#include "teeth.h"

namespace qs::skullgen {
namespace {

using glm::vec3;
using namespace sdf;

// Bilateral symmetry: everything is modelled for x >= 0 and mirrored.
vec3 mirror(vec3 p) {
  return {std::abs(p.x), p.y, p.z};
}

// A vertical plate following the segment a-b in the xz plane (a.y, b.y unused): half thickness
// `half`, spanning [lo, hi] in y, interpolated from a's end to b's end. Edges rounded by r.
struct PlateEnd {
  vec3 at;
  float lo, hi, half;
};
float plate(vec3 p, const PlateEnd& a, const PlateEnd& b, float r) {
  const glm::vec2 pa(p.x - a.at.x, p.z - a.at.z), ba(b.at.x - a.at.x, b.at.z - a.at.z);
  const float h = std::clamp(glm::dot(pa, ba) / glm::dot(ba, ba), 0.0f, 1.0f);
  const float half = a.half + (b.half - a.half) * h;
  const float lo = a.lo + (b.lo - a.lo) * h, hi = a.hi + (b.hi - a.hi) * h;
  const float dxz = glm::length(pa - ba * h) - (half - r);
  const float dy = std::abs(p.y - 0.5f * (lo + hi)) - (0.5f * (hi - lo) - r);
  const glm::vec2 d(dxz, dy);
  return glm::length(glm::max(d, glm::vec2(0.0f))) + std::min(std::max(d.x, d.y), 0.0f) - r;
}

const std::vector<Tooth>& upper_teeth() {
  static const std::vector<Tooth> teeth = lay_teeth({-2.85f, 1.42f, 1.45f, 1.1f, 1.75f, true});
  return teeth;
}
const std::vector<Tooth>& lower_teeth() {
  static const std::vector<Tooth> teeth = lay_teeth({-2.85f, 1.32f, 1.25f, 0.5f, 1.12f, false});
  return teeth;
}

}  // namespace

float cranium_sdf(vec3 p) {
  const vec3 q = mirror(p);
  // Braincase: a long ovoid, a rounder frontal bone, and the occipital base.
  float d = ellipsoid(q, {0, 4.4f, 0.9f}, {3.05f, 2.5f, 3.6f});
  d = smin(d, ellipsoid(q, {0, 4.3f, -1.2f}, {2.6f, 2.45f, 2.5f}), 0.8f);
  d = smin(d, ellipsoid(q, {0, 2.5f, 1.7f}, {2.2f, 0.9f, 2.0f}), 0.8f);
  // Mastoid processes behind the jaw joints.
  d = smin(d, ellipsoid(q, {2.05f, 1.95f, 1.0f}, {0.3f, 0.45f, 0.35f}), 0.4f);
  // Upper face mass that the orbits and the nose are cut into.
  d = smin(d, ellipsoid(q, {0, 2.75f, -2.55f}, {2.2f, 1.45f, 1.4f}), 0.6f);
  // Temple hollows behind the orbits, above the zygomatic arches.
  d = carve(d, ellipsoid(q, {3.05f, 3.75f, -0.9f}, {0.6f, 1.0f, 1.5f}), 0.5f);
  // Brow ridge.
  const float brow = std::min(capsule(q, {0, 4.12f, -3.74f}, {1.25f, 4.22f, -3.62f}, 0.3f),
                              capsule(q, {1.25f, 4.22f, -3.62f}, {2.25f, 4.0f, -3.0f}, 0.28f));
  d = smin(d, brow, 0.35f);
  // Cheekbones, the lateral orbital rims and the zygomatic arches running back to the ear.
  float cheek = ellipsoid(q, {2.0f, 2.75f, -2.9f}, {0.75f, 0.55f, 0.6f});
  cheek = smin(cheek, capsule(q, {2.05f, 2.9f, -3.05f}, {2.2f, 4.0f, -3.0f}, 0.22f), 0.2f);
  const float arch = std::min(capsule(q, {2.3f, 2.7f, -2.5f}, {2.85f, 2.7f, -0.9f}, 0.24f),
                              capsule(q, {2.85f, 2.7f, -0.9f}, {2.7f, 2.55f, 0.5f}, 0.24f));
  d = smin(d, smin(cheek, arch, 0.3f), 0.35f);
  // Maxilla: the alveolar ridge and palate that hold the upper teeth.
  d = smin(d, elliptic_slab(q, {0, 1.85f, -2.75f}, 1.6f, 1.7f, 0.4f, 0.2f), 0.5f);
  // Eye sockets: deep ovals that slope down as they go back, so from the front one looks at
  // their roofs, which face away from the (overhead) lights.
  const vec3 eu(1.0f, 0.0f, 0.0f), ev = glm::normalize(vec3(0.0f, 1.0f, 1.05f)),
                                   ew = glm::normalize(glm::cross(eu, ev));
  d = carve(
      d,
      ellipsoid(q, {1.25f, 3.3f, -3.5f}, eu, glm::normalize(glm::cross(ew, eu)), ew, {0.86f, 0.58f, 1.85f}),
      0.25f);
  // Nasal aperture: a pear, wide at the bottom, under a narrow bridge; it too slopes down inside.
  const vec3 nv = glm::normalize(vec3(0.0f, 1.0f, 0.8f)), nw = glm::cross(vec3(1, 0, 0), nv);
  const float nose = smin(ellipsoid(q, {0, 2.42f, -3.85f}, {1, 0, 0}, nv, nw, {0.46f, 0.52f, 1.4f}),
                          ellipsoid(q, {0, 2.85f, -3.85f}, {1, 0, 0}, nv, nw, {0.25f, 0.36f, 1.4f}), 0.2f);
  d = carve(d, nose, 0.15f);
  d = smin(d, capsule(q, {0, 3.7f, -3.62f}, {0, 3.3f, -3.82f}, 0.16f), 0.15f);
  return smin(d, teeth_sdf(upper_teeth(), q), 0.08f);
}

float mandible_sdf(vec3 p) {
  const vec3 q = mirror(p);
  // Body: a U of plates from the chin back to the angle of the jaw.
  const PlateEnd chain[] = {{{0, 0, -3.95f}, 0.0f, 0.88f, 0.3f},
                            {{0.85f, 0, -3.7f}, 0.02f, 0.88f, 0.3f},
                            {{1.5f, 0, -2.95f}, 0.06f, 0.88f, 0.28f},
                            {{1.95f, 0, -1.85f}, 0.1f, 0.9f, 0.26f},
                            {{2.2f, 0, -0.6f}, 0.14f, 1.0f, 0.24f}};
  float d = plate(q, chain[0], chain[1], 0.15f);
  for (int i = 1; i + 1 < 5; ++i) d = smin(d, plate(q, chain[i], chain[i + 1], 0.15f), 0.1f);
  // Chin.
  d = smin(d, ellipsoid(q, {0, 0.3f, -4.05f}, {0.8f, 0.35f, 0.32f}), 0.3f);
  // Ramus rising up and back to the condyle, with the coronoid process in front of it.
  const vec3 u(1, 0, 0), v = glm::normalize(vec3(0, 2.0f, 0.7f)), w = glm::cross(u, v);
  d = smin(d, oriented_box(q, {2.25f, 1.15f, -0.25f}, u, v, w, {0.2f, 1.05f, 0.68f}, 0.18f), 0.3f);
  d = smin(d, ellipsoid(q, {2.3f, 2.25f, 0.25f}, {0.4f, 0.22f, 0.26f}), 0.15f);
  d = smin(d, capsule(q, {2.22f, 1.3f, -0.8f}, {2.15f, 2.2f, -1.05f}, 0.18f), 0.25f);
  return smin(d, teeth_sdf(lower_teeth(), q), 0.08f);
}

}  // namespace qs::skullgen
