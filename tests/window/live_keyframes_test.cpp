// LiveKeyframes: reloads from disk, rejection of invalid files with the last good clip kept, and the
// overlay table's edits, add/delete and atomic save.
#include <sys/resource.h>
#include <unistd.h>

#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "app/core/live_keyframes.h"
#include "app/core/quat_display.h"
#include "io/keyframes_json.h"
#include "support/files.h"
#include "support/keyframe_texts.h"

namespace {

namespace fs = std::filesystem;
using qs::app::KeyRow;
using qs::app::LiveKeyframes;

const char* kThreeKeys = R"({
  "version": 1,
  "loop": true,
  "keyframes": [
    {"time": 0, "translation": [0, 0, 0], "scale": 1, "rotation": {"axis": [0, 1, 0], "degrees": 0}},
    {"time": 2, "translation": [4, 0, 0], "scale": 2, "rotation": {"axis": [0, 1, 0], "degrees": 90}},
    {"time": 4, "translation": [4, 4, 0], "scale": 1, "rotation": {"axis": [1, 0, 0], "degrees": 60}}
  ]
}
)";
const char* const kTwoKeys = qs::test::kTwoKeysJson;
// Line 3, column 12: a string where the time must be a number.
const char* kInvalid = R"({"version": 1, "keyframes": [
  {"time": 0, "translation": [0, 0, 0], "scale": 1, "rotation": {"axis": [0, 1, 0], "degrees": 0}},
  {"time": "two", "translation": [0, 0, 0], "scale": 1, "rotation": {"axis": [0, 1, 0], "degrees": 0}}]}
)";

std::string test_name() {
  return ::testing::UnitTest::GetInstance()->current_test_info()->name();
}

class LiveKeyframesTest : public ::testing::Test {
 protected:
  void SetUp() override {
    file_ = dir_.path() / "keys.json";
    write(kThreeKeys);
    log_ = std::tmpfile();
  }
  void TearDown() override { std::fclose(log_); }
  void write(const std::string& text) { std::ofstream(file_, std::ios::binary | std::ios::trunc) << text; }
  std::string log_text() {
    std::fflush(log_);
    std::rewind(log_);
    std::string s;
    char buf[512];
    while (std::fgets(buf, sizeof buf, log_)) s += buf;
    return s;
  }
  qs::test::ScratchDir dir_{"live_" + test_name()};
  fs::path file_;
  std::FILE* log_ = nullptr;
};

TEST_F(LiveKeyframesTest, LoadsTheFileAndFillsTheTable) {
  LiveKeyframes k(file_, log_);
  ASSERT_EQ(k.clip().size(), 3u);
  ASSERT_EQ(k.rows().size(), 3u);
  EXPECT_FLOAT_EQ(k.rows()[1].time, 2.0f);
  EXPECT_FLOAT_EQ(k.rows()[1].translation.x, 4.0f);
  EXPECT_FLOAT_EQ(k.rows()[1].scale.y, 2.0f);
  EXPECT_NEAR(k.rows()[1].degrees, 90.0f, 1e-3f);
  EXPECT_NEAR(k.rows()[1].axis.y, 1.0f, 1e-5f);
  EXPECT_NEAR(k.rows()[2].degrees, 60.0f, 1e-3f);
  EXPECT_NEAR(k.rows()[2].axis.x, 1.0f, 1e-5f);
  EXPECT_TRUE(k.error().empty());
  EXPECT_FALSE(k.dirty());
}

TEST_F(LiveKeyframesTest, FirstLoadFailureThrowsWithTheDiagnostic) {
  write(kInvalid);
  try {
    LiveKeyframes k(file_, log_);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(file_.string() + ":3:"), std::string::npos) << e.what();
  }
}

TEST_F(LiveKeyframesTest, ValidReloadReplacesTheClipAndLogs) {
  LiveKeyframes k(file_, log_);
  const auto gen = k.generation();
  write(kTwoKeys);
  EXPECT_TRUE(k.reload());
  EXPECT_EQ(k.clip().size(), 2u);
  EXPECT_FALSE(k.clip().loop());
  EXPECT_GT(k.generation(), gen);
  EXPECT_FLOAT_EQ(k.clip().sample(0.5f).translation.x, 2.0f);
  EXPECT_NE(log_text().find("keyframes: reloaded " + file_.string() + " (2 keys)"), std::string::npos)
      << log_text();
}

TEST_F(LiveKeyframesTest, InvalidReloadKeepsTheLastGoodClip) {
  LiveKeyframes k(file_, log_);
  const auto gen = k.generation();
  write(kInvalid);
  EXPECT_FALSE(k.reload());
  EXPECT_EQ(k.clip().size(), 3u);
  EXPECT_EQ(k.generation(), gen);
  EXPECT_EQ(k.rejected(), 1u);
  EXPECT_EQ(k.error().rfind(file_.string() + ":3:12:", 0), 0u) << k.error();
  const std::string log = log_text();
  EXPECT_NE(log.find("keyframes: " + file_.string() + ":3:12:"), std::string::npos) << log;
  EXPECT_NE(log.find("(keeping the last good animation)"), std::string::npos) << log;
  ASSERT_EQ(k.rejection().size(), 1u);  // every error, for the window's --report
  EXPECT_EQ(k.rejection()[0].file, file_.string());
  EXPECT_EQ(k.rejection()[0].line, 3);
  EXPECT_EQ(k.rejection()[0].column, 12);
  // A valid file afterwards clears the error.
  write(kTwoKeys);
  EXPECT_TRUE(k.reload());
  EXPECT_TRUE(k.error().empty());
  EXPECT_EQ(k.clip().size(), 2u);
}

// world() is the window's per-frame call: its sampler must follow every new clip, also one shorter than
// the segment its cursor stood in (under ASan a sampler left on the old clip fails here too).
TEST_F(LiveKeyframesTest, WorldFollowsReloadsAndEdits) {
  LiveKeyframes k(file_, log_);
  for (float t = 0.0f; t < 3.9f; t += 0.1f) k.world(t);  // cursor in the last of the 3-key clip's segments
  EXPECT_EQ(glm::vec3(k.world(4.0f)[3]), glm::vec3(4, 4, 0));
  write(kTwoKeys);
  ASSERT_TRUE(k.reload());
  EXPECT_EQ(glm::vec3(k.world(3.9f)[3]), glm::vec3(3, 2, 1));  // clamped to the new clip's last key
  EXPECT_EQ(glm::vec3(k.world(0.5f)[3]), glm::vec3(2, 2, 2));
  ASSERT_TRUE(k.remove(1));
  EXPECT_EQ(glm::vec3(k.world(0.5f)[3]), glm::vec3(1, 2, 3));  // the edited one-key clip
  write(kInvalid);
  ASSERT_FALSE(k.reload());
  EXPECT_EQ(glm::vec3(k.world(0.5f)[3]), glm::vec3(1, 2, 3));  // a rejection keeps the last good clip
}

TEST_F(LiveKeyframesTest, EditingTranslationChangesOnlyThatKey) {
  LiveKeyframes k(file_, log_);
  const qs::math::Quat q0 = k.clip().keys()[0].rotation, q2 = k.clip().keys()[2].rotation;
  KeyRow r = k.rows()[1];
  r.translation.y = -3.0f;
  EXPECT_TRUE(k.edit(1, r));
  EXPECT_TRUE(k.dirty());
  EXPECT_FLOAT_EQ(k.clip().keys()[1].translation.y, -3.0f);
  // Rotations of untouched keys are not re-derived from axis/degrees: bit-identical.
  EXPECT_TRUE(qs::math::equal(k.clip().keys()[0].rotation, q0));
  EXPECT_TRUE(qs::math::equal(k.clip().keys()[2].rotation, q2));
}

TEST_F(LiveKeyframesTest, EditingAxisAngleSetsTheQuaternion) {
  LiveKeyframes k(file_, log_);
  KeyRow r = k.rows()[0];
  r.axis = {0.0f, 0.0f, 2.0f};
  r.degrees = 180.0f;
  EXPECT_TRUE(k.edit(0, r));
  const qs::math::Quat q = k.clip().keys()[0].rotation;  // 180° about z: (0, 0, 1, 0)
  EXPECT_NEAR(q.x, 0.0f, 1e-6f);
  EXPECT_NEAR(q.y, 0.0f, 1e-6f);
  EXPECT_NEAR(std::fabs(q.z), 1.0f, 1e-6f);
  EXPECT_NEAR(q.w, 0.0f, 1e-6f);
}

TEST_F(LiveKeyframesTest, KeysAndPoseForTheOverlaysRotationReadOut) {
  LiveKeyframes k(file_, log_);
  ASSERT_EQ(k.keys().size(), k.rows().size());
  // Key 1 is 90° about y: (0, sin 45°, 0, cos 45°); at t = 2 the pose is that key.
  const float s = std::sqrt(0.5f);
  EXPECT_NEAR(k.keys()[1].rotation.y, s, 1e-6f);
  const qs::math::Quat q = k.pose(2.0f).rotation;
  EXPECT_NEAR(q.y, s, 1e-6f);
  EXPECT_NEAR(q.w, s, 1e-6f);
  // An edit as a quaternion reaches the keys as the row's axis + degrees: (½, ½, ½, ½) is 120° about
  // (1, 1, 1)/√3.
  KeyRow r = k.rows()[2];
  const qs::app::AxisDegrees a = qs::app::axis_degrees({0.5f, 0.5f, 0.5f, 0.5f});
  r.axis = a.axis;
  r.degrees = a.degrees;
  EXPECT_TRUE(k.edit(2, r));
  for (float c :
       {k.keys()[2].rotation.x, k.keys()[2].rotation.y, k.keys()[2].rotation.z, k.keys()[2].rotation.w})
    EXPECT_NEAR(c, 0.5f, 1e-5f);
}

TEST_F(LiveKeyframesTest, InvalidEditKeepsTheClipAndBlocksSave) {
  LiveKeyframes k(file_, log_);
  KeyRow r = k.rows()[1];
  r.time = 5.0f;  // after key 2 (t = 4): out of order
  EXPECT_FALSE(k.edit(1, r));
  EXPECT_FLOAT_EQ(k.clip().keys()[1].time, 2.0f);
  EXPECT_FLOAT_EQ(k.rows()[1].time, 5.0f);  // the edit stays visible
  EXPECT_NE(k.error().find("keyframes[2].time"), std::string::npos) << k.error();
  const auto before = fs::last_write_time(file_);
  EXPECT_FALSE(k.save());
  EXPECT_EQ(fs::last_write_time(file_), before);
  r.time = 3.0f;  // fixed
  EXPECT_TRUE(k.edit(1, r));
  EXPECT_TRUE(k.error().empty());
  EXPECT_FLOAT_EQ(k.clip().keys()[1].time, 3.0f);
}

TEST_F(LiveKeyframesTest, ZeroAxisIsRejected) {
  LiveKeyframes k(file_, log_);
  KeyRow r = k.rows()[1];
  r.axis = {0.0f, 0.0f, 0.0f};
  EXPECT_FALSE(k.edit(1, r));
  EXPECT_NE(k.error().find("axis"), std::string::npos);
  EXPECT_FALSE(k.save());
}

TEST_F(LiveKeyframesTest, AddInsertsHalfwayWithTheSampledPose) {
  LiveKeyframes k(file_, log_);
  EXPECT_TRUE(k.add_after(0));
  ASSERT_EQ(k.clip().size(), 4u);
  EXPECT_FLOAT_EQ(k.clip().keys()[1].time, 1.0f);
  EXPECT_FLOAT_EQ(k.clip().keys()[1].translation.x, 2.0f);  // halfway from 0 to 4
  EXPECT_FLOAT_EQ(k.clip().keys()[1].scale.x, 1.5f);
  EXPECT_TRUE(k.add_after(3));  // after the last: one second later, same pose
  ASSERT_EQ(k.clip().size(), 5u);
  EXPECT_FLOAT_EQ(k.clip().keys()[4].time, 5.0f);
  EXPECT_FLOAT_EQ(k.clip().keys()[4].translation.y, 4.0f);
  EXPECT_EQ(k.rows().size(), 5u);
}

TEST_F(LiveKeyframesTest, DeleteRemovesTheKey) {
  LiveKeyframes k(file_, log_);
  EXPECT_TRUE(k.remove(1));
  ASSERT_EQ(k.clip().size(), 2u);
  EXPECT_FLOAT_EQ(k.clip().keys()[1].time, 4.0f);
  EXPECT_FALSE(k.remove(7));
}

TEST_F(LiveKeyframesTest, SaveWritesWhatTheLoaderReadsBack) {
  LiveKeyframes k(file_, log_);
  KeyRow r = k.rows()[2];
  r.translation = {-1.5f, 0.25f, 9.0f};
  ASSERT_TRUE(k.edit(2, r));
  ASSERT_TRUE(k.add_after(0));
  ASSERT_TRUE(k.save());
  EXPECT_FALSE(k.dirty());
  const qs::io::LoadResult back = qs::io::load_keyframes(file_);
  ASSERT_TRUE(back.clip);
  ASSERT_EQ(back.clip->size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    const auto& a = back.clip->keys()[i];
    const auto& b = k.clip().keys()[i];
    EXPECT_EQ(a.time, b.time);
    EXPECT_EQ(a.translation, b.translation);
    EXPECT_EQ(a.scale, b.scale);
    EXPECT_TRUE(qs::math::equal(a.rotation, b.rotation));
  }
  EXPECT_EQ(back.clip->keys()[3].translation, glm::vec3(-1.5f, 0.25f, 9.0f));
  // No temporary files left beside it.
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir_.path())) files += e.is_regular_file();
  EXPECT_EQ(files, 1);
}

TEST_F(LiveKeyframesTest, SaveFailureKeepsTheOriginal) {
  LiveKeyframes k(file_, log_);
  ASSERT_TRUE(k.add_after(0));
  // Make every write past 16 bytes fail, even as root (permissions would not stop root): the save's
  // temporary file cannot be written, so the original must be left as it was.
  rlimit old{};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &old), 0);
  const auto old_handler = std::signal(SIGXFSZ, SIG_IGN);  // EFBIG instead of the signal
  rlimit tiny = old;
  tiny.rlim_cur = 16;
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &tiny), 0);
  const bool saved = k.save();
  ::setrlimit(RLIMIT_FSIZE, &old);
  std::signal(SIGXFSZ, old_handler);
  EXPECT_FALSE(saved);
  EXPECT_NE(k.error().find("save:"), std::string::npos);
  EXPECT_EQ(qs::io::load_keyframes(file_).clip->size(), 3u);
  for (const auto& e : fs::directory_iterator(dir_.path()))
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos)
        << "temporary left behind: " << e.path();
}

// --- Save keeps the author's form (io::write_authored), expected texts written by hand --------------

// Hand-written: axis/degrees with a negative angle, a quaternion key, a uniform and a vector scale, an
// explicit interpolation, odd spacing and number spellings, "loop" after the keys.
const char* kHandWritten = R"({ "version": 1,
  "keyframes": [
    {"time": 0,   "translation": [-7, 0.0, 0], "scale": 0.25, "rotation": {"axis": [0, 1, 0], "degrees": -30}},
    {"time": 2.5, "translation": [0, 2, 1e1],  "scale": [1, 2, 1],
     "rotation": {"quaternion": [0, 0, 0, 1]}, "interpolation": "step"},
    {"rotation": {"degrees": 45, "axis": [1, 1, 2]}, "time": 4, "translation": [7, 0, 0], "scale": 0.5}
  ],
  "loop": true
}
)";

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST_F(LiveKeyframesTest, SavingAnUnchangedHandWrittenFileGivesItBackByteForByte) {
  for (const char* text : {kHandWritten, kThreeKeys, kTwoKeys}) {
    write(text);
    LiveKeyframes k(file_, log_);
    ASSERT_TRUE(k.save()) << k.error();
    EXPECT_EQ(read_file(file_), text);
  }
}

TEST_F(LiveKeyframesTest, RowsShowTheAuthorsAxisAndSign) {
  write(kHandWritten);
  LiveKeyframes k(file_, log_);
  EXPECT_EQ(k.rows()[0].axis, glm::vec3(0.0f, 1.0f, 0.0f));
  EXPECT_EQ(k.rows()[0].degrees, -30.0f);
  EXPECT_EQ(k.rows()[2].axis, glm::vec3(1.0f, 1.0f, 2.0f));  // not normalized
  EXPECT_EQ(k.rows()[2].degrees, 45.0f);
}

TEST_F(LiveKeyframesTest, AnEditedKeyKeepsItsFormAndTheRestItsBytes) {
  write(kHandWritten);
  LiveKeyframes k(file_, log_);
  KeyRow r0 = k.rows()[0];
  r0.degrees = -32.5f;         // axis + degrees stays axis + degrees
  r0.scale = glm::vec3(0.3f);  // a uniform scale stays a number
  r0.translation.x = 0.0f;
  ASSERT_TRUE(k.edit(0, r0)) << k.error();
  KeyRow r2 = k.rows()[2];
  r2.interpolation = qs::anim::Interpolation::Step;  // no "interpolation" written before: added at the end
  ASSERT_TRUE(k.edit(2, r2)) << k.error();
  k.set_loop(false);
  ASSERT_TRUE(k.save()) << k.error();
  EXPECT_EQ(read_file(file_), R"({ "version": 1,
  "keyframes": [
    {"time": 0,   "translation": [0, 0, 0], "scale": 0.3, "rotation": {"axis": [0, 1, 0], "degrees": -32.5}},
    {"time": 2.5, "translation": [0, 2, 1e1],  "scale": [1, 2, 1],
     "rotation": {"quaternion": [0, 0, 0, 1]}, "interpolation": "step"},
    {"rotation": {"degrees": 45, "axis": [1, 1, 2]}, "time": 4, "translation": [7, 0, 0], "scale": 0.5, "interpolation": "step"}
  ],
  "loop": false
}
)");
  EXPECT_FALSE(k.dirty());
  EXPECT_EQ(k.rows()[0].degrees, -32.5f);
}

TEST_F(LiveKeyframesTest, ANewKeyTakesTheBundledFilesStyle) {
  LiveKeyframes k(file_, log_);  // kThreeKeys
  ASSERT_TRUE(k.add_after(2));   // t = 5, the last key's pose: axis (1, 0, 0), 60 degrees
  KeyRow r = k.rows()[3];
  r.axis = {0.0f, 0.0f, 1.0f};
  r.degrees = -0.0f;  // never written as -0
  ASSERT_TRUE(k.edit(3, r));
  ASSERT_TRUE(k.save()) << k.error();
  const std::string text = read_file(file_);
  EXPECT_NE(
      text.find(
          R"(    {"time": 4, "translation": [4, 4, 0], "scale": 1, "rotation": {"axis": [1, 0, 0], "degrees": 60}},
    {"time": 5, "translation": [4, 4, 0], "scale": 1,
     "rotation": {"axis": [0, 0, 1], "degrees": 0}}
  ]
}
)"),
      std::string::npos)
      << text;
}

TEST_F(LiveKeyframesTest, SaveToACopyLeavesTheOriginalAndWatchesTheCopy) {
  LiveKeyframes k(file_, log_);
  const fs::path copy = dir_.path() / "user" / "skull.json";
  k.set_save_path(copy);
  EXPECT_EQ(k.save_path(), copy);
  KeyRow r = k.rows()[1];
  r.time = 3.0f;
  ASSERT_TRUE(k.edit(1, r));
  ASSERT_TRUE(k.save()) << k.error();
  EXPECT_EQ(read_file(file_), kThreeKeys);  // untouched
  EXPECT_EQ(k.path(), copy);
  std::string want = kThreeKeys;
  want.replace(want.find(R"({"time": 2,)"), 11, R"({"time": 3,)");
  EXPECT_EQ(read_file(copy), want);
  EXPECT_EQ(k.save_path(), copy);  // from now on the copy is the file
}

}  // namespace
