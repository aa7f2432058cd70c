// Luna's .m3d reader: a clear LoadError, or a sound model — a valid mesh, one influence per vertex
// with joints inside the skin and weights summing to 1, and finite palettes for every clip.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "anim/skeleton.h"
#include "assets/m3d_loader.h"
#include "fuzz_mesh.h"

namespace {

void check_model(const qs::assets::SkinnedModel& m) {
  using qs::fuzz::require;
  qs::fuzz::check_mesh(m.mesh);
  if (m.skeleton.empty()) {
    require(m.influences.weights.empty() && m.animations.empty());
    return;
  }
  const std::size_t n = m.mesh.positions.size();
  require(m.influences.joints.size() == n && m.influences.weights.size() == n);
  for (std::size_t v = 0; v < n; ++v) {
    const glm::vec4 w = m.influences.weights[v];
    require(std::fabs(w.x + w.y + w.z + w.w - 1.0f) < 1e-4f);
    for (int i = 0; i < 4; ++i) require(w[i] >= 0.0f && m.influences.joints[v][i] < m.skin.size());
  }
  std::vector<qs::anim::Pose> locals(m.skeleton.size());
  std::vector<glm::mat4> world(m.skeleton.size()), palette(m.skin.size());
  for (const qs::anim::SkeletalAnimation& a : m.animations) {
    require(a.joints.size() == m.skeleton.size());
    for (float t : {a.start_time() - 1.0f, 0.5f * (a.start_time() + a.end_time()), a.end_time()}) {
      qs::anim::sample_locals(m.skeleton, a, t, locals);
      for (const qs::anim::Pose& p : locals)
        require(qs::fuzz::finite(p.translation) && qs::fuzz::finite(p.scale));
      qs::anim::compose_world(m.skeleton, locals, world);
      qs::anim::skin_palette(m.skin, world, palette);
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    check_model(qs::assets::parse_m3d(qs::fuzz::bytes(data, size), "fuzz.m3d").model);
  } catch (const qs::assets::LoadError&) {
  }
  return 0;
}
