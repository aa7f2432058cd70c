// gltf_skin.h's rig as a SkinnedModel: through anim::Skeleton::build and anim::Skin::build (apart from
// gltf_skin.cpp so that what needs only the rig, `pose` and `check`, does not link the skeleton).
#include "assets/gltf_model.h"
#include "assets/gltf_skin.h"

#include <algorithm>

namespace qs::assets {

SkinnedModel parse_gltf_skinned(std::string_view bytes, const std::string& name,
                                const std::filesystem::path& base_dir, const AnimationSelection& selection) {
  GltfRig rig = read_gltf_rig(bytes, name, base_dir, selection, true);
  if (rig.skinned_node < 0)
    throw LoadError(name + ": has no skinned mesh (expected a scene node with both \"mesh\" and \"skin\")");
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
