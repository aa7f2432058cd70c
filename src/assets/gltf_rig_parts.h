// Internals of the glTF rig importer (gltf_skin.h; src/assets only): its three steps over a parsed
// file — the node tree, the animation, the skin and its mesh — and the memory budget they share.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "assets/gltf_anim_data.h"
#include "assets/gltf_skin.h"

namespace qs::assets::gltf_rig {

// What the importer may still allocate for data whose size the file's counts set (keys, vertices,
// indices, matrices): taken before each allocation, refused when the file's counts would go beyond it.
class Budget {
 public:
  Budget(std::size_t bytes, const std::string& file) : left_(bytes), file_(file) {}
  // Takes count × bytes_each or throws LoadError("FILE: WHAT: N elements would need ... bytes ...").
  void take(std::size_t count, std::size_t bytes_each, const std::string& what);

 private:
  std::size_t left_;
  const std::string& file_;
};

// rig.joints, node_of_joint and joint_of_node from the default scene (see read_gltf_rig's checks).
void read_tree(const tinygltf::Model& m, const std::string& file, GltfRig& rig);
// rig.animation and rig.animations for the selection.
void read_animation(const tinygltf::Model& m, const std::vector<gltf_anim::RawAnimation>& anims,
                    const std::string& file, const AnimationSelection& selection, GltfRig& rig,
                    Budget& budget);
// The first skinned mesh node's skin, mesh and influences, when there is one.
void read_skin(const tinygltf::Model& m, const std::string& file, GltfRig& rig, Budget& budget);
// For a node tree (is_node_tree): every mesh node's primitives as one mesh, each vertex bound to its
// node's joint alone, identity inverse binds (gltf_scene_tree.cpp).
void read_tree_mesh(const tinygltf::Model& m, const std::string& file, GltfRig& rig, Budget& budget);

// A primitive's attribute accessor, -1 when absent.
int attribute(const tinygltf::Primitive& p, const char* name);
// What one primitive will allocate, taken from the budget before any primitive is read (primitives
// may share accessors, so a small file can name many times its size in vertices).
void reserve_primitive(const tinygltf::Model& m, const tinygltf::Primitive& p, const std::string& what,
                       const std::string& file, Budget& budget);
// One TRIANGLES primitive's positions, normals, UVs and indices appended to `mesh` in the book's axes
// (z negated, each triangle re-wound so it stays counter-clockwise); returns its vertex count.
std::size_t append_primitive(const tinygltf::Model& m, const tinygltf::Primitive& p, const std::string& what,
                             const std::string& file, Mesh& mesh);

}  // namespace qs::assets::gltf_rig
