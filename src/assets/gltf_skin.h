// glTF 2.0 node trees and skins (issue 22): the default scene's nodes as a skeleton (parents before
// children), the selected animation's channels on every node they animate, and the first skinned mesh
// with its JOINTS_0 / WEIGHTS_0 influences and its skin. Read through the same hardened path as glTF
// meshes and animations (gltf_model.h, gltf_anim_data.h), converted to the book's axes like the
// animation importer (anim::switch_handedness: z negated), so world and skin matrices come out in the
// scene's axes as `pose`'s "world" does.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <glm/mat4x4.hpp>

#include "anim/skeleton.h"
#include "assets/gltf_animation.h"
#include "assets/mesh.h"
#include "assets/skinned_model.h"

namespace qs::assets {

// The selection word for every animation at once (unless the file has an animation of that name).
inline constexpr std::string_view kAllAnimations = "all";

// A glTF file's node tree, animation and skin, every check done, before anim::Skeleton::build and
// anim::Skin::build: what `pose` and `check` need without the skeleton jobs.
struct GltfRig {
  std::vector<anim::Joint> joints;         // the scene's nodes in pre-order (parents before children)
  std::vector<std::size_t> node_of_joint;  // each joint's glTF node index
  std::vector<int> joint_of_node;          // per glTF node: its joint, -1 when the scene leaves it out
  anim::SkeletalAnimation animation;       // one clip per joint (empty: the joint keeps its rest pose)
  std::vector<std::size_t> animations;     // the glTF animations `animation` holds (none, one or all)
  std::vector<std::uint32_t> mesh_joints;  // the joints whose node has a mesh, in joint order
  int skinned_node = -1;                   // the first node (in joint order) with a mesh and a skin
  int skin_index = -1;                     // its skin
  std::vector<std::uint32_t> skin_joints;  // the skin's joints as joint indices (skins[].joints mapped)
  std::vector<glm::mat4> inverse_bind;     // one per skin joint, book axes (S·IB·S); identity if absent
  Mesh mesh;                               // the skinned node's mesh, bind pose, book axes; finalized
  Influences influences;                   // one per mesh vertex, renormalised
  // Set for a node tree read as a model (is_node_tree, read_gltf_rig's as_model): skin_joints are
  // mesh_joints, inverse_bind identities, and mesh every mesh node's primitives in its node's own
  // space, each vertex with weight 1 on its node.
  bool tree_mesh = false;
  std::vector<std::string> warnings;  // "FILE: what was ignored"
  // With as_model: each glTF animation alone, in the file's order (index i: animation i).
  std::vector<anim::SkeletalAnimation> every;
};

// Whether the scene plays as a node tree where a model stands (render, the window; gltf_scene_tree.cpp):
// no skinned mesh node, two or more mesh nodes, and the animation moves one of them or a node above one.
// A scene with one mesh stays one plain mesh, read by the mesh loader as before, whatever moves it: that
// is the skull's case, whose motion is the keyframes clip's (quatskull's own export puts the skull's
// animation on the node above its mesh).
bool is_node_tree(const GltfRig& rig);

// Reads the file's default scene (scene 0 if none is marked). as_model: also each animation alone
// (GltfRig::every) and a node tree's meshes (tree_mesh), what a SkinnedModel needs. selection.animation: ""
// the first animation (none: every joint at rest), a name or an index, or "all": every animation at once, as
// Blender writes one per object (a node animated by two of them is refused). selection.node is not used.
// The skin part is read when the scene has a node with both "mesh" and "skin" (the first in joint
// order); its node's own transform does not move the mesh (glTF: only the joints' world matrices do).
// Refused with LoadError("FILE: FIELD: what is wrong; what was expected"): a node that is its own
// ancestor (a cycle), a node with two parents, a scene root that has a parent, more than
// anim::kMaxJoints nodes in the scene, rest poses that are not finite or have a zero scale, node matrices
// that are not translation × rotation × scale; a skin with no joints or more than anim::kMaxJoints, a
// joint node outside the scene, inverseBindMatrices that are not MAT4 float, one per joint, finite and
// invertible; JOINTS_0 not VEC4 UNSIGNED_BYTE/SHORT, WEIGHTS_0 not VEC4 float or normalized
// UNSIGNED_BYTE/SHORT, either missing or not one per vertex, a joint index outside the skin (with a
// weight above 0), weights that are negative, not finite or sum to 0, and the same for JOINTS_1 /
// WEIGHTS_1 when either is there (one without the other is refused; each vertex keeps its 4 largest of
// the 8 weights, renormalised, and one warning says how many vertices lost an influence); everything
// load_gltf_animation refuses in the animation's channels, and whatever tinygltf and the accessor checks
// refuse. Memory: what the accessors' counts imply is checked against the file's size before anything is
// allocated.
GltfRig read_gltf_rig(std::string_view bytes, const std::string& name, const std::filesystem::path& base_dir,
                      const AnimationSelection& selection = {}, bool as_model = false);
GltfRig load_gltf_rig(const std::filesystem::path& path, const AnimationSelection& selection = {});

// The rig as a SkinnedModel: a skinned mesh node's, or a node tree's (is_node_tree) as a skin with one
// influence per vertex: its skeleton is the scene's nodes, its palette their world matrices, and
// mesh.bounds the box of the tree at rest (where fit_into_box puts it), not of the node-space positions.
// Refuses files with neither. `animations` holds every glTF
// animation in the file's order (so animations[i] is animation i, and a name finds its own), and when
// the selection is "all" one more at the end, named "all", with every animation at once. The selection
// is checked as read_gltf_rig checks it. Throws LoadError as above and for what Skeleton::build and
// Skin::build refuse beyond that: a node with a negative (mirroring) scale.
SkinnedModel parse_gltf_skinned(std::string_view bytes, const std::string& name,
                                const std::filesystem::path& base_dir,
                                const AnimationSelection& selection = {});
SkinnedModel load_gltf_skinned(const std::filesystem::path& path, const AnimationSelection& selection = {});

}  // namespace qs::assets
