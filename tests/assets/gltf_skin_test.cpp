// The glTF rig importer (assets/gltf_skin.h) on the Blender 3.4 exports of tools/make-test-rigs.py
// (tests/gltf/data) and on small hand-built files: the node tree's order, the mesh in the book's axes
// against the plain glTF mesh loader, the bind pose giving identity skin matrices, the animations on
// every node (and all at once), normalized integer weights, more than 4 influences (tests/gltf/odd), and
// the refusals the CLI corpus does not
// reach (tests/gltf/bad, gltf.cli_skin, holds the rest).
#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "anim/skeleton.h"
#include "assets/gltf_loader.h"
#include "assets/gltf_skin.h"
#include "support/errors.h"
#include "support/gltf_builder.h"

namespace {

using namespace qs;

const std::string kData = std::string(QS_SOURCE_DIR) + "/tests/gltf/data/";

TEST(GltfRig, TwistRigTreeIsInPreOrderWithTheSkinMappedToJoints) {
  const assets::GltfRig rig = assets::load_gltf_rig(kData + "twist_linear.glb");
  // nodes: 0 tip, 1 mid (children 0), 2 root (1), 3 tube (mesh + skin), 4 chain (3, 2); scene [4].
  ASSERT_EQ(rig.joints.size(), 5u);
  EXPECT_EQ(rig.node_of_joint, (std::vector<std::size_t>{4, 3, 2, 1, 0}));
  std::vector<int> parents;
  for (const anim::Joint& j : rig.joints) parents.push_back(j.parent);
  EXPECT_EQ(parents, (std::vector<int>{-1, 0, 0, 2, 3}));
  EXPECT_EQ(rig.joints[4].name, "tip");
  EXPECT_EQ(rig.joint_of_node, (std::vector<int>{4, 3, 2, 1, 0}));
  EXPECT_EQ(rig.skinned_node, 3);
  EXPECT_EQ(rig.skin_joints, (std::vector<std::uint32_t>{2, 3, 4}));  // skins[0].joints = nodes 2, 1, 0
  // The tip's rest translation (0, 1, 0) has no z to negate; its rotation is the identity.
  EXPECT_EQ(rig.joints[4].rest.translation, glm::vec3(0, 1, 0));
}

TEST(GltfRig, MeshIsThePlainLoadersWithZNegatedAndTrianglesRewound) {
  const assets::GltfRig rig = assets::load_gltf_rig(kData + "twist_linear.glb");
  const assets::Mesh plain = assets::load_gltf(kData + "twist_linear.glb");  // the tube node is at identity
  ASSERT_EQ(rig.mesh.positions.size(), plain.positions.size());
  for (std::size_t v = 0; v < plain.positions.size(); ++v) {
    const glm::vec3 p = plain.positions[v];
    EXPECT_EQ(rig.mesh.positions[v], glm::vec3(p.x, p.y, -p.z)) << v;
    EXPECT_EQ(rig.mesh.normals[v], glm::vec3(plain.normals[v].x, plain.normals[v].y, -plain.normals[v].z))
        << v;
  }
  ASSERT_EQ(rig.mesh.indices.size(), plain.indices.size());
  for (std::size_t t = 0; t < plain.indices.size(); t += 3) {
    EXPECT_EQ(rig.mesh.indices[t], plain.indices[t]);
    EXPECT_EQ(rig.mesh.indices[t + 1], plain.indices[t + 2]);
    EXPECT_EQ(rig.mesh.indices[t + 2], plain.indices[t + 1]);
  }
  ASSERT_EQ(rig.influences.weights.size(), plain.positions.size());
  for (const glm::vec4& w : rig.influences.weights) EXPECT_NEAR(w.x + w.y + w.z + w.w, 1.0f, 1e-6f);
}

TEST(GltfRig, TheRestPoseIsTheBindPoseSoEverySkinMatrixIsTheIdentity) {
  // Blender binds the tube in the armature's rest pose: world(rest) × inverse bind = I, in either axes.
  const assets::SkinnedModel m = assets::load_gltf_skinned(kData + "twist_bezier.glb");
  std::vector<anim::Pose> locals(m.skeleton.size());
  std::vector<glm::mat4> world(m.skeleton.size()), palette(m.skin.size());
  for (std::size_t j = 0; j < m.skeleton.size(); ++j) locals[j] = m.skeleton.joints()[j].rest;
  anim::compose_world(m.skeleton, locals, world);
  anim::skin_palette(m.skin, world, palette);
  for (const glm::mat4& p : palette)
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) EXPECT_NEAR(p[c][r], c == r ? 1.0f : 0.0f, 1e-6f);
}

TEST(GltfRig, AnimationsMoveTheirNodesAndAllPlaysEveryOne) {
  const assets::SkinnedModel twist = assets::load_gltf_skinned(kData + "twist_linear.glb");
  ASSERT_EQ(twist.animations.size(), 1u);
  EXPECT_EQ(twist.animations[0].name, "twist");
  std::vector<bool> moved;
  for (const anim::Clip& c : twist.animations[0].joints) moved.push_back(!c.empty());
  EXPECT_EQ(moved, (std::vector<bool>{false, false, false, true, true}));  // mid and tip
  // hier.glb: node 1 'parent' (joint 0) with child node 0 'child' (joint 1), one action each.
  const auto moved_in = [](const assets::GltfRig& r) {
    return std::vector<bool>{!r.animation.joints[0].empty(), !r.animation.joints[1].empty()};
  };
  EXPECT_EQ(moved_in(assets::load_gltf_rig(kData + "hier.glb")), (std::vector<bool>{true, false}));
  EXPECT_EQ(moved_in(assets::load_gltf_rig(kData + "hier.glb", {"child_action", ""})),
            (std::vector<bool>{false, true}));
  const assets::GltfRig all = assets::load_gltf_rig(kData + "hier.glb", {"all", ""});
  EXPECT_EQ(moved_in(all), (std::vector<bool>{true, true}));
  EXPECT_EQ(all.animations, (std::vector<std::size_t>{0, 1}));
  EXPECT_EQ(all.animation.name, "all");
}

TEST(GltfRig, ASkinnedModelHoldsEveryAnimationInOrderAndAllWhenAsked) {
  // The twist rig has one animation: animations[0] is it, and "all" adds it once more under that name.
  const std::string file = kData + "twist_linear.glb";
  EXPECT_EQ(assets::load_gltf_skinned(file, {"0", ""}).animations.size(), 1u);
  const assets::SkinnedModel all = assets::load_gltf_skinned(file, {"all", ""});
  ASSERT_EQ(all.animations.size(), 2u);
  EXPECT_EQ(all.animations[0].name, "twist");
  EXPECT_EQ(all.animations[1].name, "all");
  EXPECT_EQ(all.animations[1].joints[4].times().size(), all.animations[0].joints[4].times().size());
  EXPECT_EQ(test::error_of<assets::LoadError>([&] {
              assets::load_gltf_skinned(file, {"walk", ""});
            }),
            file + ": has no animation named 'walk' (animations: 0 'twist')");
}

TEST(GltfRig, AFileWithoutASkinIsARigWithoutASkinnedNode) {
  // As a model it is a node tree (gltf_scene_tree_test.cpp).
  EXPECT_EQ(assets::load_gltf_rig(kData + "hier.glb").skinned_node, -1);
}

// One triangle on two joints with the given JOINTS_0 / WEIGHTS_0 accessors' data and types.
template <typename J, typename W>
std::string skinned_triangle(const std::vector<J>& joints, int joint_type, const std::vector<W>& weights,
                             int weight_type, bool normalized) {
  test::GltfBuilder b;
  const std::vector<float> pos = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  b.accessor(b.view(pos), 5126, 3, "VEC3");
  b.accessor(b.view(joints), joint_type, 3, "VEC4");
  b.accessor(b.view(weights), weight_type, 3, "VEC4", normalized ? ",\"normalized\":true" : "");
  return b.json(
      R"("scenes":[{"nodes":[0,2]}],"nodes":[{"children":[1]},{"translation":[0,0,2]},{"mesh":0,"skin":0}],)"
      R"("skins":[{"joints":[1,0]}],"meshes":[{"primitives":[{"attributes":{"POSITION":0,"JOINTS_0":1,"WEIGHTS_0":2}}]}])");
}

TEST(GltfRig, NormalizedIntegerWeightsAreDecodedAndRenormalised) {
  const std::vector<std::uint16_t> joints = {1, 0, 0, 0, 0, 1, 0, 0, 1, 0, 0, 0};
  const std::vector<std::uint8_t> weights = {200, 55, 0, 0, 100, 100, 0, 0, 255, 0, 0, 0};
  const assets::GltfRig rig =
      assets::read_gltf_rig(skinned_triangle(joints, 5123, weights, 5121, true), "t.gltf", ".");
  EXPECT_FLOAT_EQ(rig.influences.weights[0].x, 200.0f / 255.0f);
  EXPECT_FLOAT_EQ(rig.influences.weights[0].y, 55.0f / 255.0f);
  EXPECT_FLOAT_EQ(rig.influences.weights[1].x, 0.5f);  // 100 + 100 of 255, renormalised
  EXPECT_EQ(rig.influences.joints[2], (std::array<std::uint16_t, 4>{1, 0, 0, 0}));
  // The skin's joint 0 is node 1, joint 1 is node 0; no inverseBindMatrices: identity, and the
  // translated node's rest translation in the book's axes.
  EXPECT_EQ(rig.skin_joints, (std::vector<std::uint32_t>{1, 0}));
  EXPECT_EQ(rig.inverse_bind, std::vector<glm::mat4>(2, glm::mat4(1.0f)));
  EXPECT_EQ(rig.joints[1].rest.translation, glm::vec3(0, 0, -2));
}

TEST(GltfRig, IntegerWeightsMustSayNormalized) {
  const std::vector<std::uint8_t> joints(12, 0), weights = {255, 0, 0, 0, 255, 0, 0, 0, 255, 0, 0, 0};
  EXPECT_EQ(
      test::error_of<assets::LoadError>([&] {
        assets::read_gltf_rig(skinned_triangle(joints, 5121, weights, 5121, false), "t.gltf", ".");
      }),
      "t.gltf: meshes[0].primitives[0] WEIGHTS_0: accessor 2 has UNSIGNED_BYTE (5121), expected FLOAT (5126) "
      "or normalized UNSIGNED_BYTE or UNSIGNED_SHORT");
}

TEST(GltfRig, AZeroWeightJointOutsideTheSkinIsIgnored) {
  const std::vector<std::uint8_t> joints = {0, 9, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0};
  const std::vector<float> weights = {1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0};
  const assets::GltfRig rig =
      assets::read_gltf_rig(skinned_triangle(joints, 5121, weights, 5126, false), "t.gltf", ".");
  EXPECT_EQ(rig.influences.joints[0], (std::array<std::uint16_t, 4>{0, 0, 0, 0}));
}

TEST(GltfRig, MoreThanFourInfluencesKeepTheFourLargestAndSayWhatWasDropped) {
  // tests/gltf/odd/make_odd.py: vertex 0 has 0.3, 0.25, 0.2, 0.1 on joints 0-3 and 0.1, 0.05 on joints 4
  // and 5 in the second set; vertex 2 has 0.1 on joint 5, then 0.5 and 0.4 on joints 2 and 3.
  const std::string file = std::string(QS_SOURCE_DIR) + "/tests/gltf/odd/six_influences.gltf";
  const assets::GltfRig rig = assets::load_gltf_rig(file);
  ASSERT_EQ(rig.influences.joints.size(), 3u);
  EXPECT_EQ(rig.influences.joints[0], (std::array<std::uint16_t, 4>{0, 1, 2, 3}));
  const glm::vec4 w0 = rig.influences.weights[0];
  EXPECT_FLOAT_EQ(w0.x, 0.3f / 0.85f);
  EXPECT_FLOAT_EQ(w0.y, 0.25f / 0.85f);
  EXPECT_FLOAT_EQ(w0.z, 0.2f / 0.85f);
  EXPECT_FLOAT_EQ(w0.w, 0.1f / 0.85f);
  EXPECT_EQ(rig.influences.joints[1], (std::array<std::uint16_t, 4>{1, 0, 0, 0}));
  EXPECT_EQ(rig.influences.weights[1], glm::vec4(1, 0, 0, 0));
  EXPECT_EQ(rig.influences.joints[2], (std::array<std::uint16_t, 4>{2, 3, 5, 0}));
  EXPECT_FLOAT_EQ(rig.influences.weights[2].x, 0.5f);
  EXPECT_FLOAT_EQ(rig.influences.weights[2].y, 0.4f);
  EXPECT_FLOAT_EQ(rig.influences.weights[2].z, 0.1f);
  EXPECT_EQ(rig.influences.weights[2].w, 0.0f);
  // One warning for the file: how many vertices lost influences, and the largest weight lost.
  ASSERT_EQ(rig.warnings.size(), 1u);
  EXPECT_EQ(rig.warnings[0],
            file +
                ": 1 of 3 vertices with JOINTS_1/WEIGHTS_1 have more than 4 influences: each "
                "keeps its 4 largest weights, renormalised; the largest weight dropped is 0.1 "
                "of its vertex's total (meshes[0].primitives[0] vertex 0)");
}

}  // namespace
