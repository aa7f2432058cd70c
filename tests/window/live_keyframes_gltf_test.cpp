// LiveKeyframes on a .glb (issue 12): it plays the file's animation, reloads it, keeps the last good
// clip on a bad file, edits keyframe-form clips in memory but never writes into the glTF file, shows the
// author's forms an export keeps in its extras, and refuses to edit clips whose tracks have their own
// times.
#include <gtest/gtest.h>

#include <filesystem>

#include "app/core/keyframes_source.h"
#include "app/core/live_keyframes.h"
#include "assets/gltf_export.h"
#include "assets/shapes.h"
#include "io/keyframes_json.h"
#include "support/files.h"

namespace {

namespace fs = std::filesystem;
using qs::app::LiveKeyframes;

qs::anim::Clip json_clip(const char* text) {
  qs::io::LoadResult r = qs::io::parse_keyframes(text, "mem.json");
  EXPECT_TRUE(r.ok());
  return std::move(*r.clip);
}

const char* kTwoKeys = R"({"version": 1, "keyframes": [
  {"time": 0, "translation": [1, 2, 3], "scale": 1, "rotation": {"quaternion": [0, 0, 0, 1]}},
  {"time": 1, "translation": [3, 2, 1], "scale": 2, "rotation": {"quaternion": [0, 0, 0, 1]}}]})";
const char* kThreeKeys = R"({"version": 1, "keyframes": [
  {"time": 0, "translation": [1, 2, 3], "scale": 1, "rotation": {"quaternion": [0, 0, 0, 1]}},
  {"time": 1, "translation": [3, 2, 1], "scale": 2, "rotation": {"quaternion": [0, 0, 0, 1]}},
  {"time": 5, "translation": [0, 0, 0], "scale": 1, "rotation": {"quaternion": [0, 1, 0, 0]}}]})";

void write_glb(const fs::path& p, const qs::anim::Clip& c) {
  qs::assets::export_glb(p, qs::assets::make_sphere(1.0f, 8, 4), {}, c);
}

TEST(LiveKeyframesGltf, PlaysReloadsAndNeverWritesIntoTheGlb) {
  qs::test::ScratchDir dir("live_gltf");
  const fs::path glb = dir.path() / "anim.glb";
  write_glb(glb, json_clip(kTwoKeys));
  LiveKeyframes k(glb, nullptr, {"0", "skull"});
  EXPECT_EQ(k.clip().size(), 2u);
  EXPECT_EQ(k.clip().sample(0).translation, glm::vec3(1, 2, 3));
  write_glb(glb, json_clip(kThreeKeys));
  EXPECT_TRUE(k.reload());
  EXPECT_EQ(k.clip().size(), 3u);
  {
    std::FILE* f = std::fopen(glb.c_str(), "wb");
    std::fputs("glTF", f);
    std::fclose(f);
  }
  EXPECT_FALSE(k.reload());
  EXPECT_EQ(k.clip().size(), 3u);  // the last good clip plays on
  ASSERT_EQ(k.rejection().size(), 1u);
  EXPECT_EQ(k.rejection()[0].file, glb.string());
  write_glb(glb, json_clip(kThreeKeys));
  ASSERT_TRUE(k.reload());
  // Keyframe-form clips can be edited in memory, but saving would replace a GLB with JSON: refused.
  EXPECT_TRUE(k.remove(2));
  EXPECT_EQ(k.clip().size(), 2u);
  const std::string before = qs::test::read_file(glb);
  EXPECT_FALSE(k.save());
  EXPECT_NE(k.error().find("is a glTF file; edits are not written into it"), std::string::npos) << k.error();
  EXPECT_EQ(qs::test::read_file(glb), before);
}

// Rotations as axis + degrees, a one-number scale, a default interpolation, the author's spacing.
const char* kAuthored = R"({"version": 1, "loop": false,
  "keyframes": [
    {"time": 0,   "translation": [1, 2, 3], "scale": 0.5, "rotation": {"axis": [1, 1, 2], "degrees": 45}},
    {"time": 1.5, "translation": [3, 2, 1], "scale": [1, 2, 3], "rotation": {"axis": [0, 0, 1], "degrees": -30},
     "interpolation": "step"},
    {"time": 4,   "translation": [0, 0, 0], "scale": 1, "rotation": {"quaternion": [0, 1, 0, 0]}}
  ]
}
)";

// The export keeps the keyframes file's text in its extras: the table shows the keys as the author wrote
// them, and saving the unchanged keys as JSON gives that file back byte for byte.
TEST(LiveKeyframesGltf, TheExportsKeyframesTextGivesTheAuthorsForms) {
  qs::test::ScratchDir dir("live_gltf_authored");
  const fs::path glb = dir.path() / "anim.glb";
  const qs::anim::Clip clip = json_clip(kAuthored);
  qs::assets::export_glb(glb, qs::assets::make_sphere(1.0f, 8, 4), {}, clip, {}, kAuthored);
  EXPECT_EQ(qs::app::authored_json(glb, clip), kAuthored);
  LiveKeyframes k(glb, nullptr);
  LiveKeyframes from_clip(glb, clip, nullptr);  // the window's constructor
  for (const LiveKeyframes* x : {&k, &from_clip}) {
    ASSERT_EQ(x->rows().size(), 3u);
    EXPECT_EQ(x->rows()[0].axis, glm::vec3(1, 1, 2));  // as written, not normalized
    EXPECT_EQ(x->rows()[0].degrees, 45.0f);
    EXPECT_EQ(x->rows()[1].degrees, -30.0f);
    EXPECT_EQ(x->rows()[1].interpolation, qs::anim::Interpolation::Step);
  }
  k.set_save_path(dir.path() / "copy.json");
  ASSERT_TRUE(k.save()) << k.error();
  EXPECT_EQ(qs::test::read_file(dir.path() / "copy.json"), kAuthored);
}

// A text that does not give the channels' keys (another clip's, as after a tool rewrote the channels and
// kept the extras) is not used: the rows come from the clip.
TEST(LiveKeyframesGltf, AKeyframesTextOfOtherKeysIsNotUsed) {
  qs::test::ScratchDir dir("live_gltf_other_text");
  const fs::path glb = dir.path() / "anim.glb";
  const qs::anim::Clip clip = json_clip(kAuthored);
  qs::assets::export_glb(glb, qs::assets::make_sphere(1.0f, 8, 4), {}, clip, {}, kThreeKeys);
  EXPECT_EQ(qs::app::authored_json(glb, clip), "");
  LiveKeyframes k(glb, nullptr);
  ASSERT_EQ(k.rows().size(), 3u);
  EXPECT_NE(k.rows()[0].axis, glm::vec3(1, 1, 2));  // from the quaternion: a unit axis
  EXPECT_NEAR(glm::length(k.rows()[0].axis), 1.0f, 1e-6f);
  EXPECT_NEAR(k.rows()[0].degrees, 45.0f, 1e-4f);
}

TEST(LiveKeyframesGltf, TracksWithTheirOwnTimesPlayButAreNotEdited) {
  qs::test::ScratchDir dir("live_gltf_tracks");
  qs::anim::Tracks t;
  t.translation.times = {0, 2};
  t.translation.values = {{0, 0, 0}, {2, 0, 0}};
  t.translation.interpolation.assign(2, qs::anim::Interpolation::Linear);
  t.scale.times = {0, 1, 2};
  t.scale.values.assign(3, glm::vec3(1));
  t.scale.interpolation.assign(3, qs::anim::Interpolation::Step);
  const fs::path glb = dir.path() / "tracks.glb";
  write_glb(glb, qs::anim::Clip::from_tracks(t));
  LiveKeyframes k(glb, nullptr);
  EXPECT_TRUE(k.rows().empty());
  EXPECT_EQ(k.world(1.0f)[3], glm::vec4(1, 0, 0, 1));
  EXPECT_FALSE(k.add_after(0));
  EXPECT_NE(k.error().find("cannot be edited as keyframes"), std::string::npos) << k.error();
  EXPECT_EQ(k.world(1.0f)[3], glm::vec4(1, 0, 0, 1));  // still playing the file's clip
}

}  // namespace
