// ClipPlayer: the sampler always plays the clip the player holds, also after the clip was replaced by a
// shorter one while the cursor stood in a segment the new clip does not have. Under ASan (the asan
// preset runs these) a sampler left pointing at the old clip's freed keys fails the test too.
#include <type_traits>
#include <vector>

#include <gtest/gtest.h>

#include "app/core/clip_player.h"

namespace {

using qs::anim::Clip;
using qs::anim::Keyframe;
using qs::app::ClipPlayer;

static_assert(!std::is_copy_constructible_v<ClipPlayer> && !std::is_copy_assignable_v<ClipPlayer>);
static_assert(!std::is_move_constructible_v<ClipPlayer> && !std::is_move_assignable_v<ClipPlayer>);

// Keys with identity rotation and unit scale, so the world matrix is a pure translation.
Clip translations(const std::vector<std::pair<float, glm::vec3>>& keys) {
  std::vector<Keyframe> ks;
  for (const auto& [t, p] : keys) {
    Keyframe k;
    k.time = t;
    k.translation = p;
    ks.push_back(k);
  }
  return Clip::build(ks, false);
}

glm::vec3 position(const glm::mat4& m) {
  return glm::vec3(m[3]);
}

TEST(ClipPlayer, PlaysTheClipItWasGiven) {
  ClipPlayer p(translations({{0, {0, 0, 0}}, {2, {4, 0, 0}}}));
  EXPECT_EQ(position(p.world(0.0f)), glm::vec3(0, 0, 0));
  EXPECT_EQ(position(p.world(1.0f)), glm::vec3(2, 0, 0));
  EXPECT_EQ(position(p.world(2.0f)), glm::vec3(4, 0, 0));
  EXPECT_EQ(p.world(1.0f)[0], glm::vec4(1, 0, 0, 0));  // identity rotation, unit scale
}

TEST(ClipPlayer, ReplacingWithAShorterClipPlaysTheNewOne) {
  ClipPlayer p(
      translations({{0, {0, 0, 0}}, {1, {1, 0, 0}}, {2, {2, 0, 0}}, {3, {3, 0, 0}}, {4, {9, 0, 0}}}));
  for (float t = 0.0f; t < 3.9f; t += 0.25f) p.world(t);  // the cursor moves on to the last segment
  EXPECT_EQ(position(p.world(3.5f)), glm::vec3(6, 0, 0));
  p.replace(translations({{0, {1, 2, 3}}, {1, {3, 2, 1}}}));  // the old clip is destroyed here
  EXPECT_EQ(p.clip().size(), 2u);
  EXPECT_EQ(position(p.world(3.5f)), glm::vec3(3, 2, 1));  // clamped to the new last key
  EXPECT_EQ(position(p.world(0.5f)), glm::vec3(2, 2, 2));
  EXPECT_EQ(position(p.world(0.0f)), glm::vec3(1, 2, 3));
}

TEST(ClipPlayer, ReplacingWithOneKeyOrNoneStaysSafe) {
  ClipPlayer p(qs::anim::default_clip());
  p.world(7.5f);
  p.replace(translations({{2, {5, 6, 7}}}));
  EXPECT_EQ(position(p.world(0.0f)), glm::vec3(5, 6, 7));
  EXPECT_EQ(position(p.world(9.0f)), glm::vec3(5, 6, 7));
  p.replace(Clip());
  EXPECT_EQ(p.world(1.0f), glm::mat4(1.0f));  // the empty clip's identity pose
}

}  // namespace
