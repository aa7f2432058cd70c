// switch_handedness: the glTF ↔ book mirror on translations, rotations and tangents, checked against
// the change of basis M·W·M computed with GLM matrices.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "anim/clip.h"
#include "anim/handedness.h"
#include "support/random_quat.h"

namespace qs::anim {
namespace {

using math::Quat;

Tracks one_key(glm::vec3 t, Quat q, glm::vec3 s) {
  Tracks tr;
  tr.translation.times = tr.rotation.times = tr.scale.times = {0.0f};
  tr.translation.values = {t};
  tr.rotation.values = {q};
  tr.scale.values = {s};
  tr.translation.interpolation = tr.rotation.interpolation = tr.scale.interpolation = {Interpolation::Linear};
  return tr;
}

TEST(Handedness, MirrorsZOnTranslationsAndXYOnRotations) {
  Tracks t = one_key({1, 2, 3}, {0.1f, 0.2f, 0.3f, 0.9f}, {4, 5, 6});
  t.translation.in_tangents = {{7, 8, 9}};
  t.translation.out_tangents = {{-7, -8, -9}};
  t.rotation.in_tangents = {{1, 2, 3, 4}};
  t.rotation.out_tangents = {{-1, -2, -3, -4}};
  const Tracks m = switch_handedness(t);
  EXPECT_EQ(m.translation.values[0], glm::vec3(1, 2, -3));
  EXPECT_EQ(m.translation.in_tangents[0], glm::vec3(7, 8, -9));
  EXPECT_EQ(m.translation.out_tangents[0], glm::vec3(-7, -8, 9));
  EXPECT_TRUE(math::equal(m.rotation.values[0], {-0.1f, -0.2f, 0.3f, 0.9f}));
  EXPECT_TRUE(math::equal(m.rotation.in_tangents[0], {-1, -2, 3, 4}));
  EXPECT_TRUE(math::equal(m.rotation.out_tangents[0], {1, 2, -3, -4}));
  EXPECT_EQ(m.scale.values[0], glm::vec3(4, 5, 6));
  EXPECT_EQ(m.translation.times, t.translation.times);
  // Its own inverse, bit for bit.
  const Tracks back = switch_handedness(m);
  EXPECT_EQ(back.translation.values, t.translation.values);
  EXPECT_TRUE(math::equal(back.rotation.values[0], t.rotation.values[0]));
}

// The defining property: converting the pose is conjugating its matrix with M = diag(1, 1, −1).
TEST(Handedness, IsTheChangeOfBasisOfTheWorldMatrix) {
  test::Rng rng(17);
  const glm::mat4 M = glm::scale(glm::mat4(1.0f), {1, 1, -1});
  for (int n = 0; n < 1000; ++n) {
    const Tracks t =
        one_key(rng.vec(), rng.unit_quat(), glm::vec3(rng.uniform(0.2f, 2), rng.uniform(0.2f, 2), 1));
    const glm::mat4 w = world_matrix(Clip::from_tracks(t).sample(0));
    const glm::mat4 expected = M * w * M;
    const glm::mat4 got = world_matrix(Clip::from_tracks(switch_handedness(t)).sample(0));
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) ASSERT_NEAR(got[c][r], expected[c][r], 1e-5f) << n;
  }
}

// Toward the viewer in glTF (+Z) is toward the book's camera (−Z: it looks along +Z); a turn to the
// viewer's left about +Y in glTF stays a turn that carries +X toward the viewer.
TEST(Handedness, TowardTheViewerStaysTowardTheViewer) {
  const Tracks gltf = one_key({0, 0, 5}, math::from_axis_angle({0, 1, 0}, -1.5707964f), glm::vec3(1));
  const Pose book = Clip::from_tracks(switch_handedness(gltf)).sample(0);
  EXPECT_EQ(book.translation, glm::vec3(0, 0, -5));
  // glTF: −90° about +Y carries +X to +Z (toward the viewer); in the book that is −Z.
  const glm::vec3 x = math::rotate(book.rotation, {1, 0, 0});
  EXPECT_NEAR(x.x, 0.0f, 1e-6f);
  EXPECT_NEAR(x.z, -1.0f, 1e-6f);
}

}  // namespace
}  // namespace qs::anim
