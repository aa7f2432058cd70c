// glTF node trees read as models (assets/gltf_skin.h: is_node_tree, parse_gltf_skinned): which scenes
// play as a tree, and a tree's mesh as a skin with one influence per vertex: every mesh node's vertices
// in its own node's space, weight 1 on that node's joint, identity inverse binds, and the bounds of the
// tree at rest. hier.glb is tools/make-test-rigs.py's two parented cubes; the expected box is worked out
// by hand from that script's sizes and locations.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "anim/skeleton.h"
#include "assets/gltf_skin.h"
#include "support/errors.h"
#include "support/gltf_builder.h"

namespace {

using namespace qs;

const std::string kData = std::string(QS_SOURCE_DIR) + "/tests/gltf/data/";

// A file with one triangle mesh (mesh 0) and, unless animated_node is -1, an animation moving that node;
// nodes_and_scene: the "scenes" and "nodes" JSON.
std::string scene(const std::string& nodes_and_scene, int animated_node) {
  test::GltfBuilder b;
  const std::vector<float> pos = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  const std::vector<float> times = {0, 1}, moves = {0, 0, 0, 0, 1, 0};
  b.accessor(b.view(pos), 5126, 3, "VEC3");
  b.accessor(b.view(times), 5126, 2, "SCALAR", R"(,"min":[0],"max":[1])");
  b.accessor(b.view(moves), 5126, 2, "VEC3");
  const std::string anim = animated_node < 0
                               ? ""
                               : R"("animations":[{"channels":[{"sampler":0,"target":{"node":)" +
                                     std::to_string(animated_node) +
                                     R"(,"path":"translation"}}],"samplers":[{"input":1,"output":2}]}],)";
  return b.json(anim + nodes_and_scene + R"(,"meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}])");
}

bool tree(const std::string& file) {
  return assets::is_node_tree(assets::read_gltf_rig(file, "t.gltf", "."));
}

TEST(GltfSceneTree, WhichScenesPlayAsATree) {
  // One mesh node moved by its own channels: the skull's case, a plain mesh.
  EXPECT_FALSE(tree(scene(R"("scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}])", 0)));
  // One mesh below an animated node: quatskull's own export, still the skull's case.
  EXPECT_FALSE(tree(scene(R"("scenes":[{"nodes":[0]}],"nodes":[{"children":[1]},{"mesh":0}])", 0)));
  // Two mesh nodes that nothing moves: a still scene, a plain mesh.
  EXPECT_FALSE(tree(scene(R"("scenes":[{"nodes":[0]}],"nodes":[{"mesh":0,"children":[1]},{"mesh":0}])", -1)));
  // Two mesh nodes, one of them moved: the tree.
  EXPECT_TRUE(tree(scene(R"("scenes":[{"nodes":[0,1]}],"nodes":[{"mesh":0},{"mesh":0}])", 1)));
  // Two mesh nodes below an animated empty: the tree.
  EXPECT_TRUE(
      tree(scene(R"("scenes":[{"nodes":[0]}],"nodes":[{"children":[1,2]},{"mesh":0},{"mesh":0}])", 0)));
  // The animated node is a sibling, above neither mesh: a still scene.
  EXPECT_FALSE(tree(scene(R"("scenes":[{"nodes":[0,1,2]}],"nodes":[{"mesh":0},{"mesh":0},{}])", 2)));
}

TEST(GltfSceneTree, EachMeshNodeIsBoundToItsOwnNodeInItsOwnSpace) {
  const assets::SkinnedModel m = assets::parse_gltf_skinned(
      scene(R"("scenes":[{"nodes":[0]}],"nodes":[{"children":[1,2]},{"mesh":0,"translation":[0,0,3]},)"
            R"({"mesh":0,"translation":[2,0,0]}])",
            0),
      "t.gltf", ".");
  EXPECT_EQ(m.skeleton.size(), 3u);
  EXPECT_EQ(std::vector<std::uint32_t>(m.skin.joints().begin(), m.skin.joints().end()),
            (std::vector<std::uint32_t>{1, 2}));
  ASSERT_EQ(m.mesh.positions.size(), 6u);
  EXPECT_EQ(m.mesh.positions[1], glm::vec3(1, 0, 0));  // the node's own space, z negated (0 here)
  EXPECT_EQ(m.mesh.positions[4], glm::vec3(1, 0, 0));
  EXPECT_EQ(m.influences.joints[2], (std::array<std::uint16_t, 4>{0, 0, 0, 0}));
  EXPECT_EQ(m.influences.joints[3], (std::array<std::uint16_t, 4>{1, 0, 0, 0}));
  for (const glm::vec4& w : m.influences.weights) EXPECT_EQ(w, glm::vec4(1, 0, 0, 0));
  // At rest the meshes stand at their nodes' translations: (0, 0, 3) in glTF is z = −3 in the book's
  // axes, and (2, 0, 0); the triangle spans 1 along x and y.
  EXPECT_EQ(m.mesh.bounds.min, glm::vec3(0, 0, -3));
  EXPECT_EQ(m.mesh.bounds.max, glm::vec3(3, 1, 0));
}

TEST(GltfSceneTree, TwoParentedCubesAreOneSkinWithAnInfluencePerVertex) {
  const assets::SkinnedModel m = assets::load_gltf_skinned(kData + "hier.glb", {"all", ""});
  ASSERT_EQ(m.skeleton.size(), 2u);  // joint 0 'parent' (node 1), joint 1 'child' (node 0)
  EXPECT_EQ(std::vector<std::uint32_t>(m.skin.joints().begin(), m.skin.joints().end()),
            (std::vector<std::uint32_t>{0, 1}));
  for (const glm::mat4& ib : m.skin.inverse_bind()) EXPECT_EQ(ib, glm::mat4(1.0f));
  // Blender's cubes: 24 vertices each (4 per face, for flat normals), the parent's first.
  ASSERT_EQ(m.mesh.positions.size(), 48u);
  for (std::size_t v = 0; v < 48; ++v) {
    EXPECT_EQ(m.influences.joints[v][0], v < 24 ? 0 : 1) << v;
    EXPECT_EQ(m.influences.weights[v], glm::vec4(1, 0, 0, 0)) << v;
    EXPECT_LE(glm::length(m.mesh.positions[v]), (v < 24 ? 0.3f : 0.15f) * 1.7321f + 1e-6f) << v;
  }
  // At rest: the parent cube (side 0.6) at glTF (1, 0.5, 0), the child (side 0.3) 2 further along
  // glTF −z (Blender's +y); in the book's axes z is negated.
  const glm::vec3 lo(0.7f, 0.2f, -0.3f), hi(1.3f, 0.8f, 2.15f);
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(m.mesh.bounds.min[c], lo[c], 1e-6f) << c;
    EXPECT_NEAR(m.mesh.bounds.max[c], hi[c], 1e-6f) << c;
  }
  ASSERT_EQ(m.animations.size(), 3u);  // parent_action, child_action, all
  EXPECT_EQ(m.animations[2].name, "all");
}

TEST(GltfSceneTree, AFileWithNeitherSkinNorTreeIsNoSkinnedModel) {
  EXPECT_EQ(test::error_of<assets::LoadError>([] {
              assets::parse_gltf_skinned(scene(R"("scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}])", 0),
                                         "t.gltf", ".");
            }),
            "t.gltf: has no skinned mesh (expected a scene node with both \"mesh\" and \"skin\") and is no "
            "node tree (two or more mesh nodes, the animation moving one or a node above one)");
}

}  // namespace
