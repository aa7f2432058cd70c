// The cursor-caching sampler gives the same poses as the stateless one, forward, backward and random.
#include <gtest/gtest.h>

#include "anim/clip.h"
#include "support/random_quat.h"

namespace qs::anim {
namespace {

bool same(const Pose& a, const Pose& b) {
  return a.translation == b.translation && a.scale == b.scale && math::equal(a.rotation, b.rotation);
}

Clip many_keys(int n, unsigned seed) {
  test::Rng rng(seed);
  std::vector<Keyframe> keys;
  float t = 0;
  for (int i = 0; i < n; ++i) {
    keys.push_back({t, rng.vec(), glm::vec3(rng.uniform(0.1f, 2)), rng.unit_quat(),
                    i % 7 == 3 ? Interpolation::Step : Interpolation::Linear});
    t += rng.uniform(0.001f, 0.2f);
  }
  return Clip::build(std::move(keys));
}

TEST(Sampler, ForwardPlaybackMatchesStateless) {
  const Clip c = many_keys(3000, 1);
  Sampler s(c);
  for (double t = -0.5; t < c.end_time() + 0.5; t += 1.0 / 60)
    EXPECT_TRUE(same(s.sample(float(t)), c.sample(float(t))));
}

TEST(Sampler, ForwardPlaybackMovesTheCursorOneStepAtATime) {
  const Clip c = many_keys(200, 2);
  Sampler s(c);
  std::size_t last = 0;
  for (double t = 0; t < c.end_time(); t += 0.0005) {
    s.sample(float(t));
    EXPECT_LE(s.cursor() - last, 1u);
    last = s.cursor();
  }
  EXPECT_EQ(last, c.size() - 2);
}

TEST(Sampler, BackwardAndRandomSeeksMatchStateless) {
  const Clip c = many_keys(3000, 3);
  Sampler s(c);
  for (double t = c.end_time() + 0.1; t > -0.1; t -= 0.037)
    EXPECT_TRUE(same(s.sample(float(t)), c.sample(float(t))));
  test::Rng rng(4);
  for (int n = 0; n < 20000; ++n) {
    const float t = rng.uniform(-1, c.end_time() + 1);
    EXPECT_TRUE(same(s.sample(t), c.sample(t)));
  }
}

TEST(Sampler, ProbesAroundEveryKey) {
  const Clip c = many_keys(100, 5);
  Sampler s(c);
  for (const Keyframe& k : c.keys()) {
    for (float t : {std::nextafter(k.time, -1e9f), k.time, std::nextafter(k.time, 1e9f)})
      EXPECT_TRUE(same(s.sample(t), c.sample(t))) << t;
    const Pose at = s.sample(k.time);
    EXPECT_EQ(at.translation, k.translation);
    EXPECT_TRUE(math::equal(at.rotation, k.rotation));
  }
}

TEST(Sampler, EmptyAndSingleKeyClips) {
  const Clip empty;
  Sampler s(empty);
  EXPECT_TRUE(same(s.sample(1.0f), Pose{}));
  const Clip one = Clip::build({{1.0f, {1, 2, 3}, glm::vec3(2), math::identity()}});
  Sampler s1(one);
  EXPECT_EQ(s1.sample(0.0f).translation, glm::vec3(1, 2, 3));
  EXPECT_EQ(s1.sample(5.0f).translation, glm::vec3(1, 2, 3));
  EXPECT_EQ(s1.cursor(), 0u);  // a one-key clip has no segment: the cursor must not wrap to SIZE_MAX
}

}  // namespace
}  // namespace qs::anim
