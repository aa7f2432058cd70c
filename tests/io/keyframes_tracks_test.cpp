// The JSON writer and clips built from tracks: shared-time tracks are written as keyframes, anything
// else is refused in words (the format has one time per key and no tangents).
#include <gtest/gtest.h>

#include <stdexcept>

#include "io/keyframes_json.h"

namespace {

using qs::anim::Interpolation;

qs::anim::Tracks tracks(std::vector<float> rotation_times) {
  qs::anim::Tracks t;
  t.translation.times = t.scale.times = {0.0f, 1.0f};
  t.translation.values = {{0, 0, 0}, {1, 2, 3}};
  t.scale.values = {glm::vec3(1), glm::vec3(2)};
  t.translation.interpolation = t.scale.interpolation = {Interpolation::Step, Interpolation::Step};
  t.rotation.times = rotation_times;
  t.rotation.values.assign(rotation_times.size(), qs::math::identity());
  t.rotation.interpolation.assign(rotation_times.size(), Interpolation::Step);
  return t;
}

TEST(KeyframesTracks, SharedTimesAreWrittenAsKeyframesAndReadBack) {
  const qs::anim::Clip c = qs::anim::Clip::from_tracks(tracks({0.0f, 1.0f}), false);
  const qs::io::LoadResult r = qs::io::parse_keyframes(qs::io::to_json(c), "mem.json");
  ASSERT_TRUE(r.ok());
  ASSERT_EQ(r.clip->keys().size(), 2u);
  EXPECT_EQ(r.clip->keys()[1].translation, glm::vec3(1, 2, 3));
  EXPECT_EQ(r.clip->keys()[0].interpolation, Interpolation::Step);
  EXPECT_FALSE(r.clip->loop());
}

TEST(KeyframesTracks, DifferentTimesAreRefused) {
  const qs::anim::Clip c = qs::anim::Clip::from_tracks(tracks({0.0f, 0.5f, 1.0f}));
  try {
    qs::io::to_json(c);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("different key times"), std::string::npos) << e.what();
  }
}

}  // namespace
