// gltf_skin.h's rig as a SkinnedModel: through anim::Skeleton::build and anim::Skin::build (apart from
// gltf_skin.cpp so that what needs only the rig, `pose` and `check`, does not link the skeleton).
#include "assets/gltf_model.h"
#include "assets/gltf_skin.h"

#include <algorithm>

namespace qs::assets {
namespace {

// The box of a node tree's mesh at rest: each vertex moved by its node's rest world matrix (the mesh
// holds node-space positions, all near their own node's origin).
Bounds rest_bounds(const anim::Skeleton& skeleton, const anim::Skin& skin, const SkinnedModel& m) {
  std::vector<anim::Pose> locals;
  for (const anim::Joint& j : skeleton.joints()) locals.push_back(j.rest);
  std::vector<glm::mat4> world(skeleton.size()), palette(skin.size());
  anim::compose_world(skeleton, locals, world);
  anim::skin_palette(skin, world, palette);
  Bounds b;
  for (std::size_t v = 0; v < m.mesh.positions.size(); ++v) {
    const glm::vec3 p(palette[m.influences.joints[v][0]] * glm::vec4(m.mesh.positions[v], 1.0f));
    b.min = v == 0 ? p : glm::min(b.min, p);
    b.max = v == 0 ? p : glm::max(b.max, p);
  }
  return b;
}

}  // namespace

SkinnedModel parse_gltf_skinned(std::string_view bytes, const std::string& name,
                                const std::filesystem::path& base_dir, const AnimationSelection& selection) {
  GltfRig rig = read_gltf_rig(bytes, name, base_dir, selection, true);
  if (rig.skinned_node < 0 && !rig.tree_mesh)
    throw LoadError(name +
                    ": has no skinned mesh (expected a scene node with both \"mesh\" and \"skin\") and is "
                    "no node tree (two or more mesh nodes, the animation moving one or a node above one)");
  SkinnedModel out;
  try {
    out.skeleton = anim::Skeleton::build(std::move(rig.joints));
    out.skin =
        anim::Skin::build(std::move(rig.skin_joints), std::move(rig.inverse_bind), out.skeleton.size());
  } catch (const anim::SkeletonError& e) {
    throw LoadError(name + ": " + e.what());
  }
  out.mesh = std::move(rig.mesh);
  out.influences = std::move(rig.influences);
  if (rig.tree_mesh) out.mesh.bounds = rest_bounds(out.skeleton, out.skin, out);
  out.animations = std::move(rig.every);
  const auto named_all = [](const anim::SkeletalAnimation& a) { return a.name == kAllAnimations; };
  if (selection.animation == kAllAnimations &&
      std::none_of(out.animations.begin(), out.animations.end(), named_all)) {
    rig.animation.name = kAllAnimations;  // also when the file has only one
    out.animations.push_back(std::move(rig.animation));
  }
  out.warnings = std::move(rig.warnings);
  for (std::string& w : out.mesh.warnings) out.warnings.push_back(std::move(w));
  return out;
}

SkinnedModel load_gltf_skinned(const std::filesystem::path& path, const AnimationSelection& selection) {
  const std::string name = path.string();
  const std::string bytes = read_gltf_file(path, name);
  return parse_gltf_skinned(bytes, name, path.parent_path(), selection);
}

}  // namespace qs::assets
