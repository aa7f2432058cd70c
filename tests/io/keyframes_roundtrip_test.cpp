// The shipped skull.json, the writer and atomic saving.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

#include "io/keyframes_json.h"
#include "support/files.h"

namespace {

namespace fs = std::filesystem;
using qs::anim::Clip;
using qs::anim::Keyframe;

void expect_bit_equal(const Clip& a, const Clip& b) {
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(a.loop(), b.loop());
  for (std::size_t i = 0; i < a.size(); ++i) {
    const Keyframe &p = a.keys()[i], &q = b.keys()[i];
    SCOPED_TRACE("key " + std::to_string(i));
    EXPECT_EQ(p.time, q.time);
    EXPECT_EQ(p.translation, q.translation);
    EXPECT_EQ(p.scale, q.scale);
    EXPECT_EQ(p.rotation.x, q.rotation.x);
    EXPECT_EQ(p.rotation.y, q.rotation.y);
    EXPECT_EQ(p.rotation.z, q.rotation.z);
    EXPECT_EQ(p.rotation.w, q.rotation.w);
    EXPECT_EQ(p.interpolation, q.interpolation);
  }
}

const fs::path kSkull = fs::path(QS_SOURCE_DIR) / "assets/animations/skull.json";

TEST(SkullJson, MatchesTheLecture) {
  const auto r = qs::io::load_keyframes(kSkull);
  ASSERT_TRUE(r.clip);
  EXPECT_TRUE(r.diagnostics.empty());
  const Clip& c = *r.clip;
  ASSERT_EQ(c.size(), 5u);
  EXPECT_TRUE(c.loop());
  // Values typed from the lecture's DefineSkullAnimation; rotations as (sin(θ/2)·n, cos(θ/2)).
  const float times[] = {0, 2, 4, 6, 8};
  const glm::vec3 t[] = {{-7, 0, 0}, {0, 2, 10}, {7, 0, 0}, {0, 1, -10}, {-7, 0, 0}};
  const float s[] = {0.25f, 0.5f, 0.25f, 0.5f, 0.25f};
  const double deg = M_PI / 180.0, r6 = 1.0 / std::sqrt(6.0);
  const double q[5][4] = {{0, std::sin(15 * deg), 0, std::cos(15 * deg)},
                          {r6 * std::sin(22.5 * deg), r6 * std::sin(22.5 * deg),
                           2 * r6 * std::sin(22.5 * deg), std::cos(22.5 * deg)},
                          {0, -std::sin(15 * deg), 0, std::cos(15 * deg)},
                          {std::sin(35 * deg), 0, 0, std::cos(35 * deg)},
                          {0, std::sin(15 * deg), 0, std::cos(15 * deg)}};
  for (int i = 0; i < 5; ++i) {
    const Keyframe& k = c.keys()[i];
    EXPECT_EQ(k.time, times[i]);
    EXPECT_EQ(k.translation, t[i]);
    EXPECT_EQ(k.scale, glm::vec3(s[i]));
    // Float sin/cos of the half angle: a few ulps (6e-8 each near 1) from the exact values.
    EXPECT_NEAR(k.rotation.x, q[i][0], 3e-7);
    EXPECT_NEAR(k.rotation.y, q[i][1], 3e-7);
    EXPECT_NEAR(k.rotation.z, q[i][2], 3e-7);
    EXPECT_NEAR(k.rotation.w, q[i][3], 3e-7);
    EXPECT_EQ(k.interpolation, qs::anim::Interpolation::Linear);
  }
}

TEST(SkullJson, EqualsTheDefaultClip) {
  const auto r = qs::io::load_keyframes(kSkull);
  ASSERT_TRUE(r.clip);
  // Both go through math::from_axis_angle with the same degree conversion, so they agree exactly.
  expect_bit_equal(*r.clip, qs::anim::default_clip());
}

TEST(Writer, SkullRoundTripsBitExactly) {
  const Clip original = qs::anim::default_clip();
  const std::string text = qs::io::to_json(original);
  const auto r = qs::io::parse_keyframes(text, "written.json");
  ASSERT_TRUE(r.clip) << text;
  EXPECT_TRUE(r.diagnostics.empty());
  expect_bit_equal(*r.clip, original);
}

TEST(Writer, Layout) {
  std::vector<Keyframe> keys(1);
  keys[0].time = 0.1f;
  keys[0].translation = {1, -2, 0.5f};
  keys[0].scale = {1, 2, 3};
  keys[0].interpolation = qs::anim::Interpolation::Step;
  EXPECT_EQ(qs::io::to_json(Clip::build(keys, false)),
            "{\n"
            "  \"version\": 1,\n"
            "  \"loop\": false,\n"
            "  \"keyframes\": [\n"
            "    {\"time\": 0.100000001, \"interpolation\": \"step\",\n"
            "     \"translation\": [1, -2, 0.5], \"scale\": [1, 2, 3],\n"
            "     \"rotation\": {\"quaternion\": [0, 0, 0, 1]}}\n"
            "  ]\n"
            "}\n");
}

TEST(Writer, RandomClipsRoundTripBitExactly) {
  std::mt19937 rng(12345);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f), pos(0.01f, 100.0f);
  std::vector<Keyframe> keys(2000);
  float t = 0.0f;
  for (Keyframe& k : keys) {
    t += pos(rng) * 0.01f;
    k.time = t;
    k.translation = {u(rng) * 1e4f, u(rng) * 1e-4f, u(rng)};
    k.scale = {pos(rng), pos(rng) * 1e-3f, pos(rng) * 1e3f};
    k.rotation = qs::math::Quat{u(rng), u(rng), u(rng), u(rng) + 1.5f};
    k.interpolation = (rng() & 1) ? qs::anim::Interpolation::Step : qs::anim::Interpolation::Linear;
  }
  const Clip original = Clip::build(keys, true);
  const auto r = qs::io::parse_keyframes(qs::io::to_json(original), "random.json");
  ASSERT_TRUE(r.clip);
  EXPECT_TRUE(r.diagnostics.empty()) << r.diagnostics[0].to_string();
  expect_bit_equal(*r.clip, original);
}

TEST(Save, LoadSaveLoadIsExact) {
  const qs::test::ScratchDir dir("io_save");
  const fs::path p = dir.path() / "saved.json";
  const auto first = qs::io::load_keyframes(kSkull);
  ASSERT_TRUE(first.clip);
  qs::io::save_keyframes(p, *first.clip);
  EXPECT_EQ(qs::test::read_file(p), qs::io::to_json(*first.clip));
  const auto second = qs::io::load_keyframes(p);
  ASSERT_TRUE(second.clip);
  expect_bit_equal(*second.clip, *first.clip);
  // Saving again replaces the file in place.
  qs::io::save_keyframes(p, qs::anim::Clip::build(std::vector<Keyframe>(1), false));
  EXPECT_FALSE(qs::io::load_keyframes(p).clip->loop());
}

TEST(Save, FailureKeepsTheOriginalAndLeavesNoTemporary) {
  const qs::test::ScratchDir dir("io_save_fail");
  const fs::path d = dir.path();
  fs::create_directories(d / "target.json");  // a directory where the file should go: rename() fails
  std::ofstream(d / "target.json" / "inside") << "keep";
  EXPECT_THROW(qs::io::save_keyframes(d / "target.json", qs::anim::default_clip()), std::runtime_error);
  EXPECT_EQ(qs::test::read_file(d / "target.json" / "inside"), "keep");
  EXPECT_EQ(dir.entry_count(), 1u);  // only target.json: the temporary was removed
  EXPECT_THROW(qs::io::save_keyframes(d / "no/such/dir/x.json", qs::anim::default_clip()),
               std::runtime_error);
}

}  // namespace
