// `check`'s node tree and skin lines: see check_rig.h.
#include "app/cli/check_rig.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <set>

#include "assets/gltf_skin.h"

namespace qs::app {
namespace {

std::string named(const char* kind, std::size_t i, const std::string& name) {
  return std::string(kind) + " " + std::to_string(i) + (name.empty() ? "" : " '" + name + "'");
}

std::string plural(std::size_t n, const char* word) {
  return std::to_string(n) + " " + word + (n == 1 ? "" : "s");
}

// The glTF animations that move each node, from the channel listing.
std::vector<std::set<std::size_t>> movers(const assets::GltfAnimationSummary& s) {
  std::vector<std::set<std::size_t>> by(s.nodes.size());
  for (std::size_t a = 0; a < s.animations.size(); ++a)
    for (const auto& ch : s.animations[a].channels)
      if (ch.node >= 0 && std::size_t(ch.node) < by.size()) by[std::size_t(ch.node)].insert(a);
  return by;
}

std::string tree(const assets::GltfRig& rig, const assets::GltfAnimationSummary& s,
                 const std::vector<std::set<std::size_t>>& by) {
  std::string out = "  scene: " + plural(rig.joints.size(), "node") + "\n";
  std::vector<std::size_t> depth(rig.joints.size(), 0);
  for (std::size_t j = 0; j < rig.joints.size(); ++j) {
    const int p = rig.joints[j].parent;
    depth[j] = p < 0 ? 0 : depth[std::size_t(p)] + 1;
    const std::size_t n = rig.node_of_joint[j];
    out += std::string(4 + 2 * depth[j], ' ') + named("node", n, s.nodes[n]);
    std::string anims;
    for (std::size_t a : by[n]) anims += (anims.empty() ? "" : ", ") + std::to_string(a);
    if (!anims.empty()) out += " (moved by animation " + anims + ")";
    if (int(n) == rig.skinned_node) out += " (skinned mesh)";
    out += "\n";
  }
  return out;
}

std::string skin(const assets::GltfRig& rig, const assets::GltfAnimationSummary& s) {
  std::string joints;
  for (std::size_t k = 0; k < rig.skin_joints.size() && k < 20; ++k) {
    const std::size_t n = rig.node_of_joint[rig.skin_joints[k]];
    joints += (k ? ", " : "") + named("node", n, s.nodes[n]);
  }
  if (rig.skin_joints.size() > 20) joints += ", ...";
  std::array<std::size_t, 5> by_count{};  // vertices with 0..4 weights above 0
  for (const auto& w : rig.influences.weights)
    ++by_count[std::size_t((w.x > 0) + (w.y > 0) + (w.z > 0) + (w.w > 0))];
  std::string influences;
  for (std::size_t k = 1; k <= 4; ++k)
    if (by_count[k] > 0)
      influences +=
          (influences.empty() ? "" : ", ") + std::to_string(by_count[k]) + " with " + std::to_string(k);
  return "  skin " + std::to_string(rig.skin_index) + ": " + plural(rig.skin_joints.size(), "joint") + " (" +
         joints + ")\n  skinned mesh: " + std::to_string(rig.mesh.positions.size()) + " vertices" + ", " +
         plural(rig.mesh.indices.size() / 3, "triangle") + "; influences per vertex: " + influences + "\n";
}

}  // namespace

std::string rig_listing(const std::string& file, const assets::GltfAnimationSummary& summary) {
  const std::vector<std::set<std::size_t>> by = movers(summary);
  bool moved_child = false;
  for (std::size_t n = 0; n < by.size() && n < summary.parents.size(); ++n)
    moved_child = moved_child || (summary.parents[n] >= 0 && !by[n].empty());
  if (summary.skins == 0 && !moved_child) return "";
  const assets::GltfRig rig = assets::load_gltf_rig(file);
  std::string out = tree(rig, summary, by);
  if (rig.skinned_node >= 0) out += skin(rig, summary);
  if (assets::is_node_tree(rig))
    out += "  node tree: --model plays its " + plural(rig.mesh_joints.size(), "mesh node") +
           ", each at its animated world matrix (render, the window; docs/skinning.md)\n";
  return out;
}

bool plays_all(const assets::GltfAnimationSummary& summary, const std::string& selection) {
  if (selection != assets::kAllAnimations) return false;
  for (const auto& a : summary.animations)
    if (a.name == selection) return false;
  return true;
}

std::string all_animations_ok(const std::string& file) {
  const assets::GltfRig rig = assets::load_gltf_rig(file, {std::string(assets::kAllAnimations), ""});
  for (const std::string& w : rig.warnings) std::fprintf(stderr, "%s\n", w.c_str());
  std::size_t moved = 0;
  float start = 0.0f, end = 0.0f;
  for (const anim::Clip& c : rig.animation.joints) {
    if (c.empty()) continue;
    start = moved == 0 ? c.start_time() : std::min(start, c.start_time());
    end = moved == 0 ? c.end_time() : std::max(end, c.end_time());
    ++moved;
  }
  char times[64];
  std::snprintf(times, sizeof times, "%.2f\u2013%.2f s", double(start), double(end));
  return file + ": ok: all " + plural(rig.animations.size(), "animation") + " at once, " +
         plural(moved, "node") + " moved, " + times + "\n";
}

}  // namespace qs::app
