#include "skull_sdf.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include <glm/geometric.hpp>

#include "sdf.h"
#include "teeth.h"

namespace qs::skullgen {
namespace {

using glm::vec2;
using glm::vec3;
using namespace sdf;

// Bilateral symmetry: everything is modelled for x >= 0 and mirrored.
vec3 mirror(vec3 p) {
  return {std::abs(p.x), p.y, p.z};
}

// p in the frame (u, v, w) placed at c.
vec3 local(vec3 p, vec3 c, vec3 u, vec3 v, vec3 w) {
  const vec3 d = p - c;
  return {glm::dot(d, u), glm::dot(d, v), glm::dot(d, w)};
}

// A vertical plate following the segment a-b in the xz plane (a.y, b.y unused): half thickness
// `half`, spanning [lo, hi] in y, interpolated from a's end to b's end. Edges rounded by r.
struct PlateEnd {
  vec3 at;
  float lo, hi, half;
};
float plate(vec3 p, const PlateEnd& a, const PlateEnd& b, float r) {
  const vec2 pa(p.x - a.at.x, p.z - a.at.z), ba(b.at.x - a.at.x, b.at.z - a.at.z);
  const float h = std::clamp(glm::dot(pa, ba) / glm::dot(ba, ba), 0.0f, 1.0f);
  const float half = a.half + (b.half - a.half) * h;
  const float lo = a.lo + (b.lo - a.lo) * h, hi = a.hi + (b.hi - a.hi) * h;
  const float dxz = glm::length(pa - ba * h) - (half - r);
  const float dy = std::abs(p.y - 0.5f * (lo + hi)) - (0.5f * (hi - lo) - r);
  const vec2 d(dxz, dy);
  return glm::length(glm::max(d, vec2(0.0f))) + std::min(std::max(d.x, d.y), 0.0f) - r;
}
template <std::size_t N>
float plate_chain(vec3 p, const std::array<PlateEnd, N>& chain, float r, float k) {
  float d = plate(p, chain[0], chain[1], r);
  for (std::size_t i = 1; i + 1 < N; ++i) d = smin(d, plate(p, chain[i], chain[i + 1], r), k);
  return d;
}

// The dental arches: the upper incisors bite just in front of and over the lower ones, and the
// back teeth meet on an occlusal plane that rises a little toward the back.
constexpr Arch kUpperArch{-1.0f, 1.62f, 3.32f, 1.40f, 0.095f, true, 1.0f};
constexpr Arch kLowerArch{-1.0f, 1.52f, 3.06f, 1.56f, 0.03f, false, 0.95f};
const std::vector<Tooth>& upper_teeth() {
  static const std::vector<Tooth> teeth = lay_teeth(kUpperArch);
  return teeth;
}
const std::vector<Tooth>& lower_teeth() {
  static const std::vector<Tooth> teeth = lay_teeth(kLowerArch);
  return teeth;
}

// An ellipsoid whose half below c.y has its own, smaller height: domed on top, tucked in underneath.
float dome(vec3 q, vec3 c, vec3 r, float r_below) {
  return ellipsoid(q, c, {r.x, q.y < c.y ? r_below : r.y, r.z});
}

// Vault: a tall parietal ovoid highest just behind the ear opening, a frontal bone rising steeply
// above the brow ridges, a rounded occiput; cut flat underneath where the cranial base is. Breadth
// over length about 0.75 (a human cranial index).
float braincase(vec3 q) {
  float d = dome(q, {0, 4.45f, 0.55f}, {3.06f, 3.35f, 2.95f}, 1.95f);
  d = smin(d, dome(q, {0, 4.8f, -1.7f}, {2.55f, 2.2f, 2.3f}, 1.4f), 1.6f);
  d = smin(d, dome(q, {0, 4.4f, 1.6f}, {2.55f, 2.1f, 1.85f}, 1.9f), 0.6f);
  // Cranial base: level under the middle (the sides tuck in above it).
  d = smax(d, 2.45f - q.y, 0.5f);
  // Temporal fossa: the side of the head above the zygomatic arch is flattened, bounded above by a
  // crisp temporal line arching from behind the orbit to above the ear.
  d = carve(d, ellipsoid(q, {3.55f, 4.0f, -0.6f}, {0.9f, 1.75f, 2.1f}), 0.15f);
  // External occipital protuberance.
  return smin(d, sphere(q, {0, 3.75f, 4.05f}, 0.2f), 0.3f);
}

// Temporal bone below the vault: mastoid process, ear canal, the joint surface the condyle meets.
float temporal(float d, vec3 q) {
  d = smin(d, ellipsoid(q, {2.35f, 2.95f, 0.9f}, {0.4f, 0.55f, 0.6f}), 0.5f);
  d = smin(d, ellipsoid(q, {2.3f, 2.55f, 0.78f}, {0.22f, 0.33f, 0.27f}), 0.35f);
  d = smin(d, ellipsoid(q, {2.3f, 3.2f, -0.1f}, {0.55f, 0.24f, 0.42f}), 0.3f);
  return carve(d, capsule(q, {3.1f, 3.1f, 0.38f}, {2.3f, 3.1f, 0.38f}, 0.15f), 0.06f);
}

// Underside: foramen magnum with the occipital condyles beside its front half.
float foramen(float d, vec3 q) {
  d = carve(d, ellipsoid(q, {0, 2.45f, 1.65f}, {0.55f, 0.6f, 0.75f}), 0.1f);
  return smin(d, ellipsoid(q, {0.58f, 2.42f, 1.25f}, {0.17f, 0.14f, 0.36f}), 0.12f);
}

// Upper face and maxilla: the masses the orbits and the nose are cut into, the alveolar ridge.
float face(float d, vec3 q) {
  d = smin(d, ellipsoid(q, {0, 3.55f, -3.0f}, {2.15f, 1.15f, 1.4f}), 0.5f);
  d = smin(d, ellipsoid(q, {0, 2.5f, -3.05f}, {1.75f, 0.75f, 1.35f}), 0.5f);
  // Sphenoid and the backs of the orbits, between the face and the cranial base.
  d = smin(d, ellipsoid(q, {0, 3.1f, -1.9f}, {1.5f, 0.7f, 1.1f}), 0.5f);
  const Arch& a = kUpperArch;
  const float ridge =
      elliptic_slab(q, {0, 2.0f, a.z_center}, a.half_width + 0.1f, a.depth + 0.08f, 0.24f, 0.12f);
  return smin(d, smax(ridge, q.z + 1.6f, 0.45f), 0.35f);
}

// Cheekbone, lateral orbital rim and the zygomatic arch, a free bridge back to the temporal bone.
float zygomatic(float d, vec3 q) {
  float z = ellipsoid(q, {2.2f, 3.2f, -3.0f}, {0.45f, 0.45f, 0.5f});
  z = smin(z, capsule(q, {2.2f, 3.4f, -3.3f}, {2.05f, 4.25f, -3.3f}, 0.18f), 0.2f);
  // The maxilla's buttress running down from the cheek to the molars.
  z = smin(z, capsule(q, {2.1f, 3.0f, -2.9f}, {1.65f, 2.1f, -2.55f}, 0.2f), 0.3f);
  const std::array<PlateEnd, 3> arch{{{{2.4f, 0, -2.8f}, 2.95f, 3.45f, 0.17f},
                                      {{2.6f, 0, -1.5f}, 3.0f, 3.38f, 0.12f},
                                      {{2.5f, 0, -0.1f}, 3.05f, 3.4f, 0.14f}}};
  z = smin(z, plate_chain(q, arch, 0.1f, 0.15f), 0.25f);
  return smin(d, z, 0.3f);
}

// Brow ridge and the orbits: sockets sloping back and in, each ringed by a raised rim.
float orbits(float d, vec3 q) {
  const float brow = smin(capsule(q, {0.0f, 4.38f, -4.25f}, {1.15f, 4.45f, -4.1f}, 0.17f),
                          capsule(q, {1.15f, 4.45f, -4.1f}, {2.05f, 4.3f, -3.45f}, 0.16f), 0.15f);
  d = smin(d, brow, 0.3f);
  // The socket axis runs back, in and down, so from the front one looks at its roof, which faces
  // away from the (overhead) lights; the opening's outer side sits lower.
  const vec3 w = glm::normalize(vec3(-0.15f, -0.35f, 1.0f));
  const vec3 u0 = glm::normalize(glm::cross(vec3(0, 1, 0), w)), v0 = glm::cross(w, u0);
  const vec3 u = 0.99f * u0 - 0.139f * v0, v = glm::cross(w, u);
  const vec3 opening{1.22f, 3.72f, -3.9f};
  d = smin(d, ellipse_ring(local(q, opening, u, v, w), 0.86f, 0.72f, 0.06f), 0.08f);
  // The socket: a rounded square at the rim, narrowing like a cone toward the back.
  const vec3 o = local(q, opening, u, v, w);
  const float taper = 1.0f - 0.45f * std::clamp(o.z / 1.6f, 0.0f, 1.0f);
  const float socket =
      taper * round_box(vec3(o.x / taper, o.y / taper, o.z - 0.35f), {0.82f, 0.7f, 1.25f}, 0.5f);
  return carve(d, socket, 0.12f);
}

// Pear-shaped nasal aperture under the nasal bones, the cavity behind it and the conchae.
float nose(float d, vec3 q) {
  const vec3 v = glm::normalize(vec3(0, 1, 0.35f)), w = glm::cross(vec3(1, 0, 0), v);
  const float aperture =
      smin(ellipsoid(local(q, {0, 2.66f, -4.2f}, {1, 0, 0}, v, w), {0, 0, 0}, {0.5f, 0.38f, 1.1f}),
           ellipsoid(local(q, {0, 3.2f, -4.2f}, {1, 0, 0}, v, w), {0, 0, 0}, {0.2f, 0.5f, 1.1f}), 0.35f);
  d = carve(d, smin(aperture, ellipsoid(q, {0, 2.6f, -3.2f}, {0.45f, 0.5f, 1.0f}), 0.2f), 0.1f);
  d = smin(d, ellipsoid(q, {0.5f, 2.55f, -3.55f}, {0.12f, 0.13f, 0.5f}), 0.1f);
  d = smin(d, capsule(q, {0.1f, 4.0f, -4.2f}, {0.13f, 3.42f, -4.45f}, 0.13f), 0.15f);
  return smin(d, capsule(q, {0, 2.4f, -4.25f}, {0, 2.42f, -4.5f}, 0.06f), 0.08f);
}

// Ramus: the plate from the angle up to the condyle behind and the coronoid process in front,
// with the mandibular notch between them (drawn in the zy plane, slightly splayed in x).
float ramus(vec3 q) {
  static const std::array<vec2, 14> outline{{{-0.5f, 0.55f},
                                             {-0.15f, 1.5f},
                                             {-0.06f, 2.6f},
                                             {-0.38f, 2.62f},
                                             {-0.62f, 2.35f},
                                             {-0.85f, 2.55f},
                                             {-1.0f, 2.78f},
                                             {-1.12f, 2.7f},
                                             {-1.25f, 2.2f},
                                             {-1.45f, 1.55f},
                                             {-1.7f, 1.0f},
                                             {-1.55f, 0.6f},
                                             {-1.0f, 0.5f},
                                             {-0.75f, 0.48f}}};
  const float d2 = polygon(vec2(q.z, q.y), outline) - 0.12f;
  return extrude(d2, q.x - (2.3f + 0.08f * (q.z + 0.7f)), 0.11f, 0.1f);
}

// Body: a U along half an ellipse from the chin back to the angle, under the lower teeth; its lower
// border rises toward the angle. Round in section.
float mandible_body(vec3 q) {
  constexpr float a = 2.0f, zc = -0.3f, half = 0.21f, r = 0.18f;
  // The front recedes below the teeth, so the chin sits under the incisors rather than ahead of them.
  const float b = 3.68f - 0.3f * std::clamp((1.2f - q.y) / 1.2f, 0.0f, 1.0f);
  const float k = glm::length(vec2(q.x / a, (q.z - zc) / b));
  const float back = std::clamp((q.z + 4.0f) / 3.35f, 0.0f, 1.0f);  // 0 at the chin, 1 at the angle
  const float lo = 0.5f * back * back, hi = 1.2f + 0.1f * back;
  const float across = (k - 1.0f) * a;
  const vec2 e(std::abs(across) - half + r, std::abs(q.y - 0.5f * (lo + hi)) - 0.5f * (hi - lo) + r);
  const float d = glm::length(glm::max(e, vec2(0.0f))) + std::min(std::max(e.x, e.y), 0.0f) - r;
  return smax(d, q.z + 0.55f, 0.3f);  // the ramus takes over behind the angle
}

// The book's keyframes were written for a skull that sits pitched 25 degrees about +x from the upright
// pose this one is modelled in (eye-ear line level): the face up, the back of the head down (issue 23).
// The asset carries that pitch and is then moved to rest on y = 0, centred in x and z. cos and sin of
// 25 degrees are written out, so no libm call enters the field (see sdf.h).
constexpr float kPitchCos = 0.906307787f, kPitchSin = 0.422618262f;  // 25 degrees
constexpr vec3 kPlacement{0.0f, -0.59f, -0.9f};
vec3 to_design(vec3 p) {
  const vec3 d = p - kPlacement;  // undo the placement, then the pitch (R^T of the rotation about +x)
  return {d.x, kPitchCos * d.y + kPitchSin * d.z, -kPitchSin * d.y + kPitchCos * d.z};
}

}  // namespace

float cranium_sdf(vec3 p) {
  const vec3 q = mirror(to_design(p));
  float d = braincase(q);
  d = temporal(d, q);
  d = foramen(d, q);
  d = face(d, q);
  d = zygomatic(d, q);
  d = orbits(d, q);
  d = nose(d, q);
  return smin(d, teeth_sdf(upper_teeth(), q), 0.06f);
}

float mandible_sdf(vec3 p) {
  const vec3 q = mirror(to_design(p));
  float d = mandible_body(q);
  // Chin: the mental protuberance and tubercles.
  d = smin(d, ellipsoid(q, {0, 0.3f, -3.76f}, {0.7f, 0.3f, 0.22f}), 0.3f);
  d = smin(d, sphere(q, {0.42f, 0.18f, -3.72f}, 0.15f), 0.2f);
  d = smin(d, ramus(q), 0.25f);
  // Condyle on its neck, meeting the joint surface under the skull.
  d = smin(d, capsule(q, {2.3f, 2.45f, -0.2f}, {2.35f, 2.85f, -0.15f}, 0.12f), 0.15f);
  d = smin(d, ellipsoid(q, {2.38f, 2.92f, -0.15f}, {0.42f, 0.17f, 0.2f}), 0.12f);
  return smin(d, teeth_sdf(lower_teeth(), q), 0.06f);
}

}  // namespace qs::skullgen
