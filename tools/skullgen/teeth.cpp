#include "teeth.h"

#include <algorithm>
#include <array>
#include <limits>

#include <glm/geometric.hpp>

#include "sdf.h"

namespace qs::skullgen {
namespace {

struct ToothKind {
  float width, depth, extra_drop;  // along the arch, radial thickness, how much longer the crown is
};
// Widths in model units; the canine reaches a little lower than its neighbours.
constexpr std::array<ToothKind, 7> kKinds{{{0.40f, 0.26f, 0.0f},
                                           {0.33f, 0.26f, 0.0f},
                                           {0.36f, 0.32f, 0.05f},
                                           {0.33f, 0.40f, 0.0f},
                                           {0.33f, 0.42f, 0.0f},
                                           {0.46f, 0.48f, 0.0f},
                                           {0.46f, 0.48f, 0.0f}}};
constexpr float kGap = 0.035f;

// The arch as a rational curve (no trigonometry, so it is bit-exact everywhere):
// t = tan(angle / 2), t = 0 is the front middle, t = 1 the widest point.
glm::vec3 arch_point(const Arch& a, float t) {
  const float d = 1.0f + t * t;
  return {a.half_width * 2.0f * t / d, 0.0f, a.z_center - a.depth * (1.0f - t * t) / d};
}

}  // namespace

std::vector<Tooth> lay_teeth(const Arch& arch) {
  std::vector<Tooth> teeth;
  constexpr float kStep = 0.0005f;
  float t = 0.0f, s = 0.0f;
  glm::vec3 prev = arch_point(arch, 0.0f);
  float start = 0.0f;  // arc length where the current tooth starts
  for (const ToothKind& kind : kKinds) {
    const float mid = start + 0.5f * kind.width;
    while (s < mid) {
      t += kStep;
      const glm::vec3 p = arch_point(arch, t);
      s += glm::length(p - prev);
      prev = p;
    }
    const glm::vec3 along = glm::normalize(arch_point(arch, t + kStep) - arch_point(arch, t - kStep));
    const glm::vec3 out(along.z, 0.0f, -along.x);
    const float y_low = arch.upper ? arch.y_low - kind.extra_drop : arch.y_low;
    const float y_high = arch.upper ? arch.y_high : arch.y_high + kind.extra_drop;
    Tooth tooth;
    tooth.center = prev + glm::vec3(0.0f, 0.5f * (y_low + y_high), 0.0f);
    tooth.along = along;
    tooth.out = out;
    tooth.half = {0.5f * (kind.width - kGap), 0.5f * (y_high - y_low), 0.5f * kind.depth};
    tooth.round = 0.7f * std::min(tooth.half.x, tooth.half.z);
    teeth.push_back(tooth);
    start += kind.width;
  }
  return teeth;
}

float teeth_sdf(const std::vector<Tooth>& teeth, glm::vec3 p) {
  float d = std::numeric_limits<float>::max();
  for (const Tooth& t : teeth)
    d = std::min(d, sdf::oriented_box(p, t.center, t.along, glm::vec3(0, 1, 0), t.out, t.half, t.round));
  return d;
}

}  // namespace qs::skullgen
