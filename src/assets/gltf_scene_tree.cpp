// A glTF scene's node tree read as a model (issue 22: "the whole scene follows"): which scenes play as a
// tree (is_node_tree), and their mesh nodes' primitives as one mesh skinned with one influence per
// vertex. A rigid node tree is exactly such a skin: with identity inverse binds each vertex's skinning
// matrix is its node's world matrix (world = parent × local), so the skinning path that plays skeletons
// draws every node where its animation puts it.
#include <cstdint>

#include "assets/gltf_rig_parts.h"
#include "assets/mesh_utils.h"

namespace qs::assets {

bool is_node_tree(const GltfRig& rig) {
  if (rig.skinned_node >= 0 || rig.mesh_joints.size() < 2) return false;
  const auto moved = [&](int j) {
    return std::size_t(j) < rig.animation.joints.size() && !rig.animation.joints[std::size_t(j)].empty();
  };
  for (const std::uint32_t j : rig.mesh_joints)
    for (int k = int(j); k >= 0; k = rig.joints[std::size_t(k)].parent)
      if (moved(k)) return true;
  return false;
}

namespace gltf_rig {

void read_tree_mesh(const tinygltf::Model& m, const std::string& file, GltfRig& rig, Budget& budget) {
  const auto mesh_of = [&](std::uint32_t joint) -> const tinygltf::Mesh& {
    const std::size_t node = rig.node_of_joint[joint];
    const int mi = m.nodes[node].mesh;
    if (std::size_t(mi) >= m.meshes.size())
      throw LoadError(file + ": nodes[" + std::to_string(node) + "].mesh: mesh " + std::to_string(mi) +
                      " does not exist (the file has " + std::to_string(m.meshes.size()) + ")");
    return m.meshes[std::size_t(mi)];
  };
  const auto label = [&](std::uint32_t joint, std::size_t p) {
    return "meshes[" + std::to_string(m.nodes[rig.node_of_joint[joint]].mesh) + "].primitives[" +
           std::to_string(p) + "]";
  };
  // Every primitive's memory first: mesh nodes may share a mesh, so a small file can name many copies.
  for (const std::uint32_t j : rig.mesh_joints)
    for (std::size_t p = 0; p < mesh_of(j).primitives.size(); ++p)
      reserve_primitive(m, mesh_of(j).primitives[p], label(j, p), file, budget);
  rig.skin_joints = rig.mesh_joints;
  rig.inverse_bind.assign(rig.skin_joints.size(), glm::mat4(1.0f));
  for (std::size_t k = 0; k < rig.skin_joints.size(); ++k) {
    const std::uint32_t j = rig.skin_joints[k];
    for (std::size_t p = 0; p < mesh_of(j).primitives.size(); ++p) {
      const std::size_t n = append_primitive(m, mesh_of(j).primitives[p], label(j, p), file, rig.mesh);
      rig.influences.joints.insert(rig.influences.joints.end(), n, {std::uint16_t(k), 0, 0, 0});
      rig.influences.weights.insert(rig.influences.weights.end(), n, glm::vec4(1.0f, 0.0f, 0.0f, 0.0f));
    }
  }
  // A primitive without normals or UVs leaves the lists short: computed for the whole mesh instead.
  if (rig.mesh.normals.size() != rig.mesh.positions.size()) rig.mesh.normals.clear();
  if (rig.mesh.uvs.size() != rig.mesh.positions.size()) rig.mesh.uvs.clear();
  finalize_mesh(file, rig.mesh);
  rig.tree_mesh = true;
}

}  // namespace gltf_rig
}  // namespace qs::assets
