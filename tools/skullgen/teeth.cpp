#include "teeth.h"

#include <algorithm>
#include <array>
#include <limits>

#include <glm/geometric.hpp>

#include "sdf.h"

namespace qs::skullgen {
namespace {

struct KindSize {
  ToothKind kind;
  float width, height, depth;  // along the arch, crown height, radial thickness (model units)
};
// From the middle backwards, in the proportions of adult upper crowns. The lower row reuses them
// scaled (Arch::scale), which makes its incisors wider than real ones so a voxel still separates them.
constexpr std::array<KindSize, 8> kRow{{{ToothKind::Incisor, 0.39f, 0.46f, 0.28f},
                                        {ToothKind::Incisor, 0.31f, 0.42f, 0.27f},
                                        {ToothKind::Canine, 0.35f, 0.52f, 0.33f},
                                        {ToothKind::Premolar, 0.32f, 0.38f, 0.40f},
                                        {ToothKind::Premolar, 0.31f, 0.37f, 0.40f},
                                        {ToothKind::Molar, 0.45f, 0.34f, 0.47f},
                                        {ToothKind::Molar, 0.42f, 0.33f, 0.45f},
                                        {ToothKind::Molar, 0.38f, 0.31f, 0.42f}}};
constexpr float kGap = 0.03f;

// The arch as a rational curve (no trigonometry, so it is bit-exact everywhere):
// t = tan(angle / 2), t = 0 is the front middle, t = 1 the widest point.
glm::vec3 arch_point(const Arch& a, float t) {
  const float d = 1.0f + t * t;
  return {a.half_width * 2.0f * t / d, 0.0f, a.z_center - a.depth * (1.0f - t * t) / d};
}

// Crown in its own frame: x along the arch, y from the neck (-half.y) to the biting edge (+half.y),
// z outward. Incisors are chisels (thin at the edge), the canine comes to a point, premolars have
// two cusps and molars four, split by grooves across the biting surface.
float crown(const Tooth& t, glm::vec3 q) {
  const glm::vec3 h = t.half;
  const float s = std::clamp((q.y + h.y) / (2.0f * h.y), 0.0f, 1.0f);  // 0 neck, 1 biting edge
  // Narrow at the neck, full width from mid-crown; thinning toward the edge for the front teeth.
  const float wa = 0.72f + 0.28f * std::min(1.0f, 1.8f * s);
  const float thin = t.kind == ToothKind::Incisor ? 0.55f : (t.kind == ToothKind::Canine ? 0.35f : 0.12f);
  const float wo = 1.0f - thin * s * s;
  const float m = std::min(wa, wo);
  const float r = 0.5f * std::min(h.x, h.z);
  float d = m * sdf::round_box(glm::vec3(q.x / wa, q.y, q.z / wo), h, r);
  const float top = h.y;
  switch (t.kind) {
    case ToothKind::Incisor:
      break;
    case ToothKind::Canine:  // two slopes down from the cusp tip to the contact points
      d = std::max(d, 0.8f * (q.y - top + 0.55f * std::abs(q.x)));
      break;
    case ToothKind::Premolar:  // a groove along the arch between the outer and inner cusp
      d = sdf::carve(d, sdf::capsule(q, {-h.x, top + 0.03f, 0.0f}, {h.x, top + 0.03f, 0.0f}, 0.07f), 0.03f);
      break;
    case ToothKind::Molar:  // a cross of grooves between four cusps
      d = sdf::carve(d, sdf::capsule(q, {-h.x, top + 0.03f, 0.0f}, {h.x, top + 0.03f, 0.0f}, 0.07f), 0.03f);
      d = sdf::carve(d, sdf::capsule(q, {0.0f, top + 0.03f, -h.z}, {0.0f, top + 0.03f, h.z}, 0.06f), 0.03f);
      break;
  }
  return d;
}

}  // namespace

std::vector<Tooth> lay_teeth(const Arch& arch) {
  std::vector<Tooth> teeth;
  constexpr float kStep = 0.0005f;
  float t = 0.0f, s = 0.0f;
  glm::vec3 prev = arch_point(arch, 0.0f);
  const float z_front = prev.z;
  float start = 0.0f;  // arc length where the current tooth starts
  for (const KindSize& k : kRow) {
    const float width = k.width * arch.scale;
    const float mid = start + 0.5f * width;
    while (s < mid) {
      t += kStep;
      const glm::vec3 p = arch_point(arch, t);
      s += glm::length(p - prev);
      prev = p;
    }
    Tooth tooth;
    tooth.kind = k.kind;
    tooth.along = glm::normalize(arch_point(arch, t + kStep) - arch_point(arch, t - kStep));
    tooth.out = glm::vec3(tooth.along.z, 0.0f, -tooth.along.x);
    tooth.bite_sign = arch.upper ? -1.0f : 1.0f;
    const float bite = arch.bite_y + arch.rise * (prev.z - z_front);
    tooth.center = prev + glm::vec3(0.0f, bite - tooth.bite_sign * 0.5f * k.height, 0.0f);
    tooth.half = {0.5f * (width - kGap), 0.5f * k.height, 0.5f * k.depth * arch.scale};
    teeth.push_back(tooth);
    start += width;
  }
  return teeth;
}

float teeth_sdf(const std::vector<Tooth>& teeth, glm::vec3 p) {
  float d = std::numeric_limits<float>::max();
  for (const Tooth& t : teeth) {
    const glm::vec3 v = p - t.center;
    // Cheap bound first: crowns are small, most samples are far from all of them.
    if (glm::dot(v, v) > (d + 0.6f) * (d + 0.6f)) continue;
    d = std::min(d, crown(t, glm::vec3(glm::dot(v, t.along), t.bite_sign * v.y, glm::dot(v, t.out))));
  }
  return d;
}

}  // namespace qs::skullgen
