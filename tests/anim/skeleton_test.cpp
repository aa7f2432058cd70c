// Skeleton, Skin and the three jobs: validation messages, and a three-bone chain whose world matrices
// and palette are worked out by hand below (probed just below, at and just above key times).
#include <gtest/gtest.h>

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "anim/skeleton.h"
#include "support/errors.h"

namespace qs::anim {
namespace {

constexpr float kHalf = 0.70710678f;  // cos 45° = sin 45°

math::Quat rot_z(float degrees) {
  const float h = glm::radians(degrees) / 2;
  return {0, 0, std::sin(h), std::cos(h)};
}

Keyframe key(float t, glm::vec3 tr, math::Quat r = {}) {
  Keyframe k;
  k.time = t;
  k.translation = tr;
  k.rotation = r;
  return k;
}

// Bone 0 (root) slides from x = 1 to x = 3; bone 1 sits 2 up, turned 90° about z throughout; bone 2
// sits 1 along bone 1's x and turns from 0° to 90° about z. Keys at t = 0 and t = 1.
struct Chain {
  Skeleton skeleton = Skeleton::build({{"root", -1, {}}, {"mid", 0, {}}, {"tip", 1, {}}});
  SkeletalAnimation anim{"Take1",
                         {Clip::build({key(0, {1, 0, 0}), key(1, {3, 0, 0})}),
                          Clip::build({key(0, {0, 2, 0}, rot_z(90)), key(1, {0, 2, 0}, rot_z(90))}),
                          Clip::build({key(0, {1, 0, 0}), key(1, {1, 0, 0}, rot_z(90))})}};
  std::array<glm::mat4, 3> world_at(float t) const {
    std::array<Pose, 3> locals;
    std::array<glm::mat4, 3> world;
    sample_locals(skeleton, anim, t, locals);
    compose_world(skeleton, locals, world);
    return world;
  }
};

void expect_near(glm::vec3 a, glm::vec3 b, float eps = 2e-6f) {
  EXPECT_NEAR(a.x, b.x, eps);
  EXPECT_NEAR(a.y, b.y, eps);
  EXPECT_NEAR(a.z, b.z, eps);
}

glm::vec3 apply(const glm::mat4& m, glm::vec3 p) {
  return glm::vec3(m * glm::vec4(p, 1.0f));
}

TEST(Skeleton, ThreeBoneWorldByHandAtHalfTime) {
  const auto w = Chain().world_at(0.5f);
  // world0 = T(2,0,0); world1 = world0·T(0,2,0)·Rz(90): origin (2,2,0); world2 = world1·T(1,0,0)·Rz(45):
  // origin (2,2,0) + Rz(90)(1,0,0) = (2,3,0), turned 135°: its x axis is (−√½, √½, 0).
  expect_near(apply(w[0], {0, 0, 0}), {2, 0, 0});
  expect_near(apply(w[1], {0, 0, 0}), {2, 2, 0});
  expect_near(apply(w[1], {1, 0, 0}), {2, 3, 0});
  expect_near(apply(w[2], {0, 0, 0}), {2, 3, 0});
  expect_near(apply(w[2], {1, 0, 0}), {2 - kHalf, 3 + kHalf, 0});
  expect_near(apply(w[2], {0, 1, 0}), {2 - kHalf, 3 - kHalf, 0});
}

TEST(Skeleton, ClampsJustBelowFirstAndJustAboveLastKey) {
  const Chain c;
  // Before t = 0: the first keys (bone 0 at x = 1, bone 2 unturned): tip (1,0,0) at (1,2,0)+(0,1,0)+(0,1,0).
  for (float t : {-1.0f, -1e-6f, 0.0f}) expect_near(apply(c.world_at(t)[2], {1, 0, 0}), {1, 4, 0});
  // At and after t = 1: bone 0 at x = 3, bone 2 turned 90° (180° in all): tip x axis is (−1, 0, 0).
  for (float t : {1.0f, 1.0f + 1e-6f, 5.0f}) expect_near(apply(c.world_at(t)[2], {1, 0, 0}), {2, 3, 0});
  // Just inside the keys: within the interpolation's step of the key values.
  expect_near(apply(c.world_at(1e-4f)[0], {0, 0, 0}), {1.0002f, 0, 0}, 1e-5f);
  expect_near(apply(c.world_at(1.0f - 1e-4f)[0], {0, 0, 0}), {2.9998f, 0, 0}, 1e-5f);
}

TEST(Skeleton, PaletteIsWorldTimesInverseBind) {
  const Chain c;
  const auto bind = c.world_at(0.0f);
  // The bind pose of bone 2 by hand: origin (1,3,0), turned 90°, so its inverse is Rz(−90)·T(−1,−3,0).
  const glm::mat4 ib2 =
      glm::rotate(glm::mat4(1), glm::radians(-90.0f), {0, 0, 1}) * glm::translate(glm::mat4(1), {-1, -3, 0});
  const Skin skin = Skin::build({2, 0}, {ib2, glm::inverse(bind[0])}, 3);
  const auto w = c.world_at(0.5f);
  std::array<glm::mat4, 2> palette;
  skin_palette(skin, w, palette);
  // A vertex at the bind tip (1,4,0) follows bone 2 to (2 − √½, 3 + √½, 0); one on bone 0 moves by +1 x.
  expect_near(apply(palette[0], {1, 4, 0}), {2 - kHalf, 3 + kHalf, 0});
  expect_near(apply(palette[1], {5, 6, 7}), {6, 6, 7});
}

TEST(Skeleton, RootMatrixPlacesEveryRoot) {
  const Chain c;
  std::array<Pose, 3> locals;
  std::array<glm::mat4, 3> world;
  sample_locals(c.skeleton, c.anim, 0.5f, locals);
  compose_world(c.skeleton, locals, world, glm::translate(glm::mat4(1), {0, 0, 10}));
  expect_near(apply(world[2], {0, 0, 0}), {2, 3, 10});
}

TEST(Skeleton, CursorsGiveTheStatelessResult) {
  const Chain c;
  std::array<Pose, 3> a, b;
  std::array<std::array<std::size_t, 3>, 3> cursors{};
  for (float t = -0.5f; t < 1.5f; t += 0.01f) {
    sample_locals(c.skeleton, c.anim, t, a);
    sample_locals(c.skeleton, c.anim, t, b, cursors);
    for (int i = 0; i < 3; ++i) {
      EXPECT_EQ(a[i].translation, b[i].translation);
      EXPECT_TRUE(math::equal(a[i].rotation, b[i].rotation));
    }
  }
}

TEST(Skeleton, EmptyClipsAndMissingClipsTakeTheRest) {
  Pose rest;
  rest.translation = {0, 0, 4};
  const Skeleton s = Skeleton::build({{"a", -1, rest}, {"b", 0, rest}});
  const SkeletalAnimation anim{"x", {Clip()}};  // one empty clip, none for joint 1
  std::array<Pose, 2> locals;
  sample_locals(s, anim, 3.0f, locals);
  EXPECT_EQ(locals[0].translation, glm::vec3(0, 0, 4));
  EXPECT_EQ(locals[1].translation, glm::vec3(0, 0, 4));
  EXPECT_EQ(anim.end_time(), 0.0f);
}

TEST(Skeleton, AnimationTimesSpanEveryJoint) {
  const SkeletalAnimation a{"x",
                            {Clip::build({key(0.5f, {}), key(2, {})}), Clip(), Clip::build({key(-1, {})})}};
  EXPECT_EQ(a.start_time(), -1.0f);
  EXPECT_EQ(a.end_time(), 2.0f);
}

TEST(Skeleton, FindByName) {
  const Chain c;
  EXPECT_EQ(c.skeleton.find("tip"), 2);
  EXPECT_EQ(c.skeleton.find("nope"), -1);
}

using test::error_of;

TEST(SkeletonErrors, NameTheEntry) {
  EXPECT_EQ(error_of<SkeletonError>([] { Skeleton::build({}); }), "joints: must have at least one joint");
  EXPECT_EQ(error_of<SkeletonError>([] {
              Skeleton::build({{"a", -1, {}}, {"b", 0, {}}, {"c", 5, {}}});
            }),
            "joints[2].parent: must be -1 or less than 2 (5)");
  EXPECT_EQ(error_of<SkeletonError>([] {
              Skeleton::build({{"a", 0, {}}});
            }),
            "joints[0].parent: must be -1 or less than 0 (0)");
  EXPECT_EQ(error_of<SkeletonError>([] {
              Skeleton::build({{"a", -2, {}}});
            }),
            "joints[0].parent: must be -1 or less than 0 (-2)");
  Pose bad;
  bad.scale = {1, 0, 1};
  EXPECT_EQ(error_of<SkeletonError>([&] {
              Skeleton::build({{"a", -1, bad}});
            }).rfind("joints[0].rest.scale:", 0),
            0u);
  bad = {};
  bad.rotation = {0, 0, 0, 0};
  EXPECT_EQ(error_of<SkeletonError>([&] {
              Skeleton::build({{"a", -1, bad}});
            }),
            "joints[0].rest.rotation: must be a non-zero finite quaternion");
  bad = {};
  bad.translation.x = NAN;
  EXPECT_NE(error_of<SkeletonError>([&] { Skeleton::build({{"a", -1, bad}}); }), "(no error)");
  EXPECT_EQ(error_of<SkeletonError>([] { Skeleton::build(std::vector<Joint>(kMaxJoints + 1)); }),
            "joints: 1025 joints, at most 1024 are supported");
}

TEST(SkinErrors, NameTheEntry) {
  EXPECT_EQ(error_of<SkeletonError>([] {
              Skin::build({0, 1, 2, 3, 77}, {}, 12);
            }),
            "skin.joints[4]: joint 77 is not in the skeleton (12 joints)");
  EXPECT_EQ(error_of<SkeletonError>([] {
              Skin::build({0, 1}, {glm::mat4(1)}, 2);
            }),
            "skin.inverse_bind: 1 matrices for 2 joints (expected one per joint, or none)");
  EXPECT_EQ(error_of<SkeletonError>([] {
              Skin::build({0, 1}, {glm::mat4(1), glm::mat4(0)}, 2);
            }),
            "skin.inverse_bind[1]: not invertible (determinant 0)");
  glm::mat4 nan(1);
  nan[3][1] = NAN;
  EXPECT_EQ(error_of<SkeletonError>([&] { Skin::build({0}, {nan}, 1); }),
            "skin.inverse_bind[0]: must be finite");
  EXPECT_EQ(error_of<SkeletonError>([] { Skin::build({}, {}, 1); }),
            "skin.joints: must have at least one joint");
  const Skin s = Skin::build({0, 0}, {}, 1);  // none: identities
  ASSERT_EQ(s.inverse_bind().size(), 2u);
  EXPECT_EQ(s.inverse_bind()[1], glm::mat4(1));
  EXPECT_TRUE(s.affine());
  glm::mat4 projective(1);
  projective[2][3] = 1;
  projective[3][3] = 2;
  EXPECT_FALSE(Skin::build({0}, {projective}, 1).affine());
}

}  // namespace
}  // namespace qs::anim
