// `pose` down a glTF node tree: see pose_tree.h.
#include "app/cli/pose_tree.h"

#include <algorithm>
#include <cstdio>

#include "anim/clip.h"
#include "app/core/exit_codes.h"
#include "assets/gltf_skin.h"

namespace qs::app {
namespace {

anim::Pose local_pose(const assets::GltfRig& rig, std::size_t joint, float t) {
  const anim::Clip& clip = rig.animation.joints[joint];
  return clip.empty() ? rig.joints[joint].rest : clip.sample(t);
}

// The world matrix of the joint's parent (identity for a root): the ancestors' locals, root first.
glm::mat4 parent_world(const assets::GltfRig& rig, std::size_t joint, float t) {
  std::vector<std::size_t> chain;
  for (int p = rig.joints[joint].parent; p >= 0; p = rig.joints[std::size_t(p)].parent)
    chain.push_back(std::size_t(p));
  glm::mat4 world(1.0f);
  for (auto it = chain.rbegin(); it != chain.rend(); ++it)
    world = world * anim::world_matrix(local_pose(rig, *it, t));
  return world;
}

// The node --node names (an index or a name; "" the first node the animations animate) as a joint.
int pick_joint(const assets::GltfRig& rig, const std::string& file, const std::string& node) {
  const auto in_scene = [&](std::size_t n) {
    return n < rig.joint_of_node.size() && rig.joint_of_node[n] >= 0;
  };
  if (node.empty()) {
    for (std::size_t j = 0; j < rig.joints.size(); ++j)
      if (!rig.animation.joints[j].empty()) return int(j);
    std::fprintf(stderr, "%s: the animations move no node of the scene\n", file.c_str());
    return -1;
  }
  const bool digits =
      node.size() <= 9 && std::all_of(node.begin(), node.end(), [](char c) { return c >= '0' && c <= '9'; });
  if (digits && in_scene(std::stoul(node))) return rig.joint_of_node[std::stoul(node)];
  for (std::size_t j = 0; j < rig.joints.size(); ++j)
    if (!digits && rig.joints[j].name == node) return int(j);
  std::fprintf(stderr, "%s: the scene has no node %s%s%s\n", file.c_str(), digits ? "" : "named '",
               node.c_str(), digits ? "" : "'");
  return -1;
}

std::string lines(const assets::GltfRig& rig, std::size_t joint, const anim::Clip* own,
                  const TreePoseRequest& r, const PoseLine& line) {
  std::string out;
  const bool root = rig.joints[joint].parent < 0;  // the world is then the local matrix as it is
  for (double td : r.times) {
    const float t = static_cast<float>(td);
    const glm::mat4 parent = root ? glm::mat4(1.0f) : parent_world(rig, joint, t);
    if (own && r.method) {
      anim::Pose p = own->sample(t);
      p.rotation = anim::rotation_quat_with(*own, *r.method, t);
      const float speed = anim::angular_speed(*own, *r.method, t);
      const glm::mat4 local = anim::world_matrix_with(*own, *r.method, t);
      out += line(t, p, root ? local : parent * local, &speed);
    } else {
      const anim::Pose p = own ? own->sample(t) : rig.joints[joint].rest;
      out += line(t, p, root ? anim::world_matrix(p) : parent * anim::world_matrix(p), nullptr);
    }
  }
  return out;
}

}  // namespace

std::optional<int> pose_in_tree(const TreePoseRequest& r, const PoseLine& line) {
  // "all" means every animation unless the file has one of that name.
  bool all = false;
  assets::ImportedAnimation single;
  try {
    single = assets::load_gltf_animation(r.file, {r.animation, r.node});
  } catch (const assets::LoadError&) {
    if (r.animation != assets::kAllAnimations) return std::nullopt;  // the plain path says what is wrong
    all = true;
  }
  try {
    if (!all) {  // a node without a parent is played as it always was, without reading the tree
      const std::vector<int> parents = assets::summarize_gltf_animations(r.file).parents;
      if (single.node_index >= parents.size() || parents[single.node_index] < 0) return std::nullopt;
    }
    const assets::GltfRig rig = assets::load_gltf_rig(r.file, {r.animation, ""});
    int joint = all ? pick_joint(rig, r.file, r.node) : -1;
    if (!all && single.node_index < rig.joint_of_node.size()) joint = rig.joint_of_node[single.node_index];
    if (!all && joint < 0) return std::nullopt;  // not in the scene: nothing above it moves it
    if (joint < 0) return static_cast<int>(kExitBadInput);
    for (const std::string& w : rig.warnings) std::fprintf(stderr, "%s\n", w.c_str());
    const anim::Clip* own = all ? &rig.animation.joints[std::size_t(joint)] : &single.clip;
    if (own->empty()) own = nullptr;  // a node no animation moves keeps its rest pose
    if (!own && r.method) {
      std::fprintf(stderr, "%s: --method needs a node the animation moves\n", r.file.c_str());
      return static_cast<int>(kExitBadInput);
    }
    std::fputs(lines(rig, std::size_t(joint), own, r, line).c_str(), stdout);
    return std::fflush(stdout) == 0 ? static_cast<int>(kExitOk) : static_cast<int>(kExitBadInput);
  } catch (const assets::LoadError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return static_cast<int>(kExitBadInput);
  }
}

}  // namespace qs::app
