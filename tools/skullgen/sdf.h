// Signed-distance primitives and blends the skull is built from (negative inside, positive outside).
// Only + - * / sqrt are used so results are bit-identical at every optimisation level (no libm
// transcendental that the compiler might constant-fold differently from the run-time library).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace qs::skullgen::sdf {

inline float sphere(glm::vec3 p, glm::vec3 c, float r) {
  return glm::length(p - c) - r;
}

// Inigo Quilez's ellipsoid bound: exact on the surface, a good distance estimate near it.
inline float ellipsoid(glm::vec3 p, glm::vec3 c, glm::vec3 r) {
  const glm::vec3 q = p - c;
  const float k0 = glm::length(q / r);
  const float k1 = glm::length(q / (r * r));
  return k1 > 0.0f ? k0 * (k0 - 1.0f) / k1 : -std::min(r.x, std::min(r.y, r.z));
}

// The same ellipsoid with its radii along the orthonormal axes u, v, w.
inline float ellipsoid(glm::vec3 p, glm::vec3 c, glm::vec3 u, glm::vec3 v, glm::vec3 w, glm::vec3 r) {
  const glm::vec3 d = p - c;
  return ellipsoid(glm::vec3(glm::dot(d, u), glm::dot(d, v), glm::dot(d, w)), glm::vec3(0.0f), r);
}

// A slab bounded by the ellipse (x / rx)^2 + ((z - c.z) / rz)^2 = 1 in the xz plane and by
// |y - c.y| <= half_y, edges rounded by r. The in-plane distance is the usual scaled estimate.
inline float elliptic_slab(glm::vec3 p, glm::vec3 c, float rx, float rz, float half_y, float r) {
  const float k = glm::length(glm::vec2((p.x - c.x) / rx, (p.z - c.z) / rz));
  const glm::vec2 d((k - 1.0f) * std::min(rx, rz) + r, std::abs(p.y - c.y) - half_y + r);
  return glm::length(glm::max(d, glm::vec2(0.0f))) + std::min(std::max(d.x, d.y), 0.0f) - r;
}

// Distance to the segment a-b, minus r.
inline float capsule(glm::vec3 p, glm::vec3 a, glm::vec3 b, float r) {
  const glm::vec3 pa = p - a, ba = b - a;
  const float h = std::clamp(glm::dot(pa, ba) / glm::dot(ba, ba), 0.0f, 1.0f);
  return glm::length(pa - ba * h) - r;
}

// Box with half extents b, edges rounded by r (b already includes r), in the box's local frame.
inline float round_box(glm::vec3 q, glm::vec3 b, float r) {
  const glm::vec3 d = glm::abs(q) - (b - glm::vec3(r));
  return glm::length(glm::max(d, glm::vec3(0.0f))) + std::min(std::max(d.x, std::max(d.y, d.z)), 0.0f) - r;
}

// A box in an arbitrary orthonormal frame (u, v, w are its axes in world space).
inline float oriented_box(glm::vec3 p, glm::vec3 c, glm::vec3 u, glm::vec3 v, glm::vec3 w, glm::vec3 b,
                          float r) {
  const glm::vec3 d = p - c;
  return round_box(glm::vec3(glm::dot(d, u), glm::dot(d, v), glm::dot(d, w)), b, r);
}

// Signed distance to a closed polygon in the plane (Inigo Quilez's winding-number form).
template <std::size_t N>
float polygon(glm::vec2 p, const std::array<glm::vec2, N>& v) {
  float d = glm::dot(p - v[0], p - v[0]);
  float s = 1.0f;
  for (std::size_t i = 0, j = N - 1; i < N; j = i, ++i) {
    const glm::vec2 e = v[j] - v[i], w = p - v[i];
    const glm::vec2 b = w - e * std::clamp(glm::dot(w, e) / glm::dot(e, e), 0.0f, 1.0f);
    d = std::min(d, glm::dot(b, b));
    const bool c0 = p.y >= v[i].y, c1 = p.y<v[j].y, c2 = e.x * w.y> e.y * w.x;
    if ((c0 && c1 && c2) || (!c0 && !c1 && !c2)) s = -s;
  }
  return s * std::sqrt(d);
}

// A planar shape of signed distance d2 (in its plane) extruded to half thickness `half` across it,
// edges rounded by r.
inline float extrude(float d2, float across, float half, float r) {
  const glm::vec2 d(d2 + r, std::abs(across) - half + r);
  return glm::length(glm::max(d, glm::vec2(0.0f))) + std::min(std::max(d.x, d.y), 0.0f) - r;
}

// Distance to an elliptic ring: the ellipse (u / a)^2 + (v / b)^2 = 1 in the plane w = 0, tube radius r.
inline float ellipse_ring(glm::vec3 q, float a, float b, float r) {
  const float k = glm::length(glm::vec2(q.x / a, q.y / b));
  return glm::length(glm::vec2((k - 1.0f) * std::min(a, b), q.z)) - r;
}

// Polynomial smooth minimum: blends two shapes with a fillet about k wide.
inline float smin(float a, float b, float k) {
  const float h = std::max(k - std::abs(a - b), 0.0f) / k;
  return std::min(a, b) - h * h * k * 0.25f;
}
inline float smax(float a, float b, float k) {
  return -smin(-a, -b, k);
}
// Carves b out of a with a fillet k wide.
inline float carve(float a, float b, float k) {
  return smax(a, -b, k);
}

}  // namespace qs::skullgen::sdf
