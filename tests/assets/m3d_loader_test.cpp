// The .m3d reader: the project's own three-bone file against hand-computed GetFinalTransforms values,
// CRLF, a static file, and the bad-file corpus (each refusal names the line and what was expected).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "anim/skeleton.h"
#include "anim/skinning.h"
#include "assets/m3d_loader.h"
#include "assets/skinned_load.h"
#include "support/errors.h"

namespace qs::assets {
namespace {

const std::string kData = std::string(QS_SOURCE_DIR) + "/tests/data/m3d/";
constexpr float kR = 0.70710678f;  // √½

std::string read(const std::string& file) {
  std::ifstream in(kData + file, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Luna's GetFinalTransforms in column terms: final[i] = toRoot[i] · offset[i].
std::vector<glm::mat4> final_transforms(const SkinnedModel& m, std::size_t clip, float t) {
  std::vector<anim::Pose> locals(m.skeleton.size());
  std::vector<glm::mat4> world(m.skeleton.size()), palette(m.skin.size());
  anim::sample_locals(m.skeleton, m.animations[clip], t, locals);
  anim::compose_world(m.skeleton, locals, world);
  anim::skin_palette(m.skin, world, palette);
  return palette;
}

void expect_matrix(const glm::mat4& got, const glm::mat4& want, float eps = 2e-6f) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) EXPECT_NEAR(got[c][r], want[c][r], eps) << "column " << c << " row " << r;
}

glm::mat4 columns(glm::vec3 c0, glm::vec3 c1, glm::vec3 c2, glm::vec3 t) {
  return glm::mat4(glm::vec4(c0, 0), glm::vec4(c1, 0), glm::vec4(c2, 0), glm::vec4(t, 1));
}

TEST(M3d, ReadsTheThreeBoneFile) {
  const M3dFile f = parse_m3d(read("three_bone.m3d"), "three_bone.m3d");
  ASSERT_TRUE(f.skinned());
  EXPECT_EQ(f.materials.size(), 1u);
  EXPECT_EQ(f.materials[0].name, "chain");
  EXPECT_EQ(f.materials[0].diffuse_map, "chain_diff.dds");
  EXPECT_EQ(f.subsets[0].face_count, 2u);
  const SkinnedModel& m = f.model;
  EXPECT_EQ(m.mesh.positions.size(), 4u);
  EXPECT_EQ(m.mesh.indices, (std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3}));  // file order
  EXPECT_EQ(m.mesh.uvs[1], glm::vec2(1, 1));
  EXPECT_EQ(m.skeleton.size(), 3u);
  EXPECT_EQ(m.skeleton.joints()[2].parent, 1);
  EXPECT_EQ(m.skeleton.joints()[2].name, "Bone2");
  ASSERT_EQ(m.animations.size(), 2u);
  EXPECT_EQ(m.animations[0].name, "Take1");
  EXPECT_EQ(m.animations[0].end_time(), 2.0f);  // the latest key of any bone
  // w3 = 1 − w0 − w1 − w2: vertex 0 is all bone 2 (slot 3), vertex 2 is ¼ bone 1 + ¾ bone 2.
  EXPECT_EQ(m.influences.weights[0], glm::vec4(0, 0, 0, 1));
  EXPECT_EQ(m.influences.joints[0][3], 2);
  EXPECT_EQ(m.influences.weights[2], glm::vec4(0.25f, 0, 0, 0.75f));
  EXPECT_EQ(m.influences.weights[1], glm::vec4(0.5f, 0.5f, 0, 0));
}

TEST(M3d, OffsetsAreTransposedToColumnVectors) {
  const SkinnedModel m = parse_m3d(read("three_bone.m3d"), "x").model;
  // BoneOffset2 is Rz(−90°)·T(0,−2,0) in column form: (x, y) → (y − 2, −x).
  const glm::vec4 p = m.skin.inverse_bind()[2] * glm::vec4(0, 3, 0, 1);
  EXPECT_EQ(p, glm::vec4(1, 0, 0, 1));
  EXPECT_EQ(m.skin.inverse_bind()[1][3], glm::vec4(0, -1, 0, 1));
}

// At t = 0.5 (worked by hand, column terms): toParent0 = T(1,0,0); toParent1 = T(0,1,0)·Rz(45°);
// toParent2 = T(0,1,0)·S(1.25) (its keys are at 0 and 2 s). toRoot1 = T(1,1,0)·Rz(45°), toRoot2 =
// T(1 − √½, 1 + √½, 0)·Rz(45°)·S(1.25). final1 = toRoot1·T(0,−1,0) = T(1 + √½, 1 − √½, 0)·Rz(45°);
// final2 = toRoot2·Rz(−90°)·T(0,−2,0) = 1.25·Rz(−45°) with translation (1 − 3.5√½, 1 − 1.5√½, 0).
TEST(M3d, FinalTransformsByHand) {
  const SkinnedModel m = parse_m3d(read("three_bone.m3d"), "x").model;
  const auto f = final_transforms(m, 0, 0.5f);
  expect_matrix(f[0], columns({1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 0}));
  expect_matrix(f[1], columns({kR, kR, 0}, {-kR, kR, 0}, {0, 0, 1}, {1 + kR, 1 - kR, 0}));
  const float s = 1.25f * kR;
  expect_matrix(f[2], columns({s, -s, 0}, {s, s, 0}, {0, 0, 1.25f}, {1 - 3.5f * kR, 1 - 1.5f * kR, 0}));
}

TEST(M3d, ClampsOutsideEachBonesKeys) {
  const SkinnedModel m = parse_m3d(read("three_bone.m3d"), "x").model;
  // Before 0: the first keys. Bones 0 and 1 are at their bind pose (final = identity); bone 2's first
  // key is unturned while its offset holds a 90° turn: final2 = T(0,2,0)·Rz(−90°)·T(0,−2,0), the turn
  // by −90° about (0, 2, 0), so x → (0, −1), y → (1, 0), translation (0,2,0) + Rz(−90°)(0,−2,0) = (−2, 2, 0).
  const auto before = final_transforms(m, 0, -0.25f);
  expect_matrix(before[0], glm::mat4(1));
  expect_matrix(before[1], glm::mat4(1));
  expect_matrix(before[2], columns({0, -1, 0}, {1, 0, 0}, {0, 0, 1}, {-2, 2, 0}));
  for (int i = 0; i < 3; ++i) expect_matrix(final_transforms(m, 0, -1e-6f)[i], before[i], 0);
  // At 1 s bone 0 and 1 have reached their last keys; just above they stay, bone 2 goes on to 2 s.
  const auto at1 = final_transforms(m, 0, 1.0f), above = final_transforms(m, 0, 1.0f + 1e-5f);
  expect_matrix(above[0], at1[0], 0);
  expect_matrix(above[1], at1[1], 0);
  expect_matrix(at1[0], glm::translate(glm::mat4(1), {2, 0, 0}));
  const auto late = final_transforms(m, 0, 10.0f), end = final_transforms(m, 0, 2.0f);
  for (int i = 0; i < 3; ++i) expect_matrix(late[i], end[i], 0);
}

TEST(M3d, SkinnedVertexByHand) {
  const SkinnedModel m = parse_m3d(read("three_bone.m3d"), "x").model;
  const auto palette = final_transforms(m, 0, 0.5f);
  std::vector<glm::vec3> p(4), n(4);
  anim::skin_lbs(palette, {m.mesh.positions, m.mesh.normals, m.influences.joints, m.influences.weights}, p,
                 n);
  // Vertex 0 (bone 2 only) is (1, 0, 0) in bone 2's bind frame: toRoot2·(1,0,0) = (1 + ¼√½, 1 + 2¼√½, 0).
  EXPECT_NEAR(p[0].x, 1 + 0.25f * kR, 2e-6f);
  EXPECT_NEAR(p[0].y, 1 + 2.25f * kR, 2e-6f);
  // Vertex 1 = ½·final0·(1,1,0) + ½·final1·(1,1,0) = ½(2,1,0) + ½(1 + √½, 1 + √½, 0).
  EXPECT_NEAR(p[1].x, 0.5f * 2 + 0.5f * (1 + kR), 2e-6f);
  EXPECT_NEAR(p[1].y, 0.5f * 1 + 0.5f * (1 + kR), 2e-6f);
}

TEST(M3d, CrlfReadsTheSame) {
  const SkinnedModel a = parse_m3d(read("three_bone.m3d"), "a").model;
  const SkinnedModel b = parse_m3d(read("three_bone_crlf.m3d"), "b").model;
  EXPECT_EQ(a.mesh.positions, b.mesh.positions);
  EXPECT_EQ(a.influences.weights, b.influences.weights);
  const auto fa = final_transforms(a, 0, 0.7f), fb = final_transforms(b, 0, 0.7f);
  for (int i = 0; i < 3; ++i) expect_matrix(fa[i], fb[i], 0);
}

TEST(M3d, StaticFile) {
  const M3dFile f = parse_m3d(read("static_quad.m3d"), "static_quad.m3d");
  EXPECT_FALSE(f.skinned());
  EXPECT_EQ(f.model.mesh.indices.size(), 6u);
  EXPECT_TRUE(f.model.influences.weights.empty());
  EXPECT_TRUE(f.materials[0].alpha_clip);
}

TEST(M3d, LoadSkinnedModelByExtensionAndAnimationsByName) {
  const SkinnedModel m = load_skinned_model(kData + "three_bone.m3d");
  EXPECT_EQ(find_animation(m, "Still", "f"), 1u);
  EXPECT_EQ(find_animation(m, "", "f"), 0u);
  EXPECT_EQ(find_animation(m, "1", "f"), 1u);
  EXPECT_EQ(test::error_of<LoadError>([&] { find_animation(m, "Run", "f"); }),
            "f: animation 'Run': not in the file (it has: Take1, Still)");
  EXPECT_NE(test::error_of<LoadError>([] { load_skinned_model(kData + "README.md"); }), "(no error)");
}

TEST(M3d, FindAnimationAmongNamesSaysWhenTheFileHasNone) {
  const std::vector<std::string> names{"a", "b"};
  EXPECT_EQ(find_animation(names, "b", "f"), 1u);
  EXPECT_EQ(test::error_of<LoadError>([&] { find_animation(names, "c", "f"); }),
            "f: animation 'c': not in the file (it has: a, b)");
  EXPECT_EQ(test::error_of<LoadError>([] { find_animation(std::vector<std::string>{}, "c", "f"); }),
            "f: animation 'c': not in the file (it has none)");
  EXPECT_EQ(test::error_of<LoadError>([] { find_animation(std::vector<std::string>{}, "", "f"); }),
            "f: the file has no animations");
}

}  // namespace
}  // namespace qs::assets
