// LiveKeyframes' undo history on real files: every kind of change (field edits, add, delete, loop, a
// reload over unsaved edits) undone and redone to the same saved bytes, more than 100 steps, one drag as
// one step, dirty() after undo to the saved state and after an edit back to the file's content; a refused
// save names the rule; Add after writes short decimals; the interpolation written as chosen.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "app/core/live_keyframes.h"
#include "io/keyframes_json.h"
#include "support/files.h"

namespace {

namespace fs = std::filesystem;
using qs::app::KeyRow;
using qs::app::LiveKeyframes;
using qs::test::read_file;

const char* kThreeKeys = R"({
  "version": 1,
  "loop": true,
  "keyframes": [
    {"time": 0.2, "translation": [0, 0, 0], "scale": 0.25, "rotation": {"axis": [0, 1, 0], "degrees": 10}},
    {"time": 0.76, "translation": [4, 0.1, 0], "scale": 0.5, "rotation": {"axis": [1, 0.3, 0], "degrees": 77}},
    {"time": 4, "translation": [4, 4, 0], "scale": [1, 2, 1], "rotation": {"axis": [1, 0, 0], "degrees": 60}}
  ]
}
)";

class LiveKeyframesUndoTest : public ::testing::Test {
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
  qs::test::ScratchDir dir_{"live_undo_" +
                            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name())};
  fs::path file_;
  std::FILE* log_ = nullptr;
};

// One of each kind of change: 6 steps.
void edit_everything(LiveKeyframes& k) {
  KeyRow r = k.rows()[1];
  r.time = 1.5f;
  ASSERT_TRUE(k.edit(1, r));
  r.translation.y = -2.0f;
  r.interpolation = qs::anim::Interpolation::Cubic;
  ASSERT_TRUE(k.edit(1, r));
  ASSERT_TRUE(k.add_after(0));
  ASSERT_TRUE(k.remove(3));
  k.set_loop(false);
  KeyRow s = k.rows()[0];
  s.scale = glm::vec3(0.75f);
  ASSERT_TRUE(k.edit(0, s));
}

TEST_F(LiveKeyframesUndoTest, EveryChangeUndoesAndRedoesToTheSameBytes) {
  LiveKeyframes k(file_, log_);
  edit_everything(k);
  ASSERT_EQ(k.undo_depth(), 6u);
  ASSERT_TRUE(k.save()) << k.error();
  const std::string edited = read_file(file_);
  EXPECT_NE(edited, kThreeKeys);
  EXPECT_NE(edited.find(R"("interpolation": "cubic")"), std::string::npos) << edited;
  EXPECT_NE(edited.find(R"("scale": 0.75)"), std::string::npos) << edited;  // still one number
  for (int i = 0; i < 6; ++i) ASSERT_TRUE(k.undo()) << i;
  EXPECT_FALSE(k.undo());
  EXPECT_TRUE(k.dirty());  // the file holds the edits now
  ASSERT_TRUE(k.save()) << k.error();
  EXPECT_EQ(read_file(file_), kThreeKeys);
  for (int i = 0; i < 6; ++i) ASSERT_TRUE(k.redo()) << i;
  EXPECT_FALSE(k.redo());
  ASSERT_TRUE(k.save()) << k.error();
  EXPECT_EQ(read_file(file_), edited);
  EXPECT_EQ(k.undone(), 6u);
  EXPECT_EQ(k.redone(), 6u);
}

TEST_F(LiveKeyframesUndoTest, UndoToTheSavedStateIsClean) {
  LiveKeyframes k(file_, log_);
  KeyRow r = k.rows()[2];
  r.degrees = 61.0f;
  ASSERT_TRUE(k.edit(2, r));
  EXPECT_TRUE(k.dirty());
  const std::uint64_t generation = k.generation();
  ASSERT_TRUE(k.undo());
  EXPECT_FALSE(k.dirty());
  EXPECT_GT(k.generation(), generation);  // the clock follows the clip undo brought back
  EXPECT_FLOAT_EQ(k.rows()[2].degrees, 60.0f);
  ASSERT_TRUE(k.redo());
  EXPECT_TRUE(k.dirty());
  EXPECT_FLOAT_EQ(k.rows()[2].degrees, 61.0f);
}

// dirty() compares content, not undo steps: a typed entry that is cancelled (ImGui writes the old value
// back within the same gesture) or a value edited back to the file's is clean; a Save of it would write
// the file's bytes, so the quit prompt does not ask about it.
TEST_F(LiveKeyframesUndoTest, BackToTheFilesContentIsCleanWhateverTheSteps) {
  LiveKeyframes k(file_, log_);
  const KeyRow before = k.rows()[1];
  KeyRow r = before;
  r.translation.x = 45.0f;  // typed "45"
  ASSERT_TRUE(k.edit(1, r, /*gesture=*/3));
  EXPECT_TRUE(k.dirty());
  ASSERT_TRUE(k.edit(1, before, /*gesture=*/3));  // Esc: the entry cancelled
  EXPECT_FALSE(k.dirty());
  r = before;
  r.degrees = 80.0f;
  ASSERT_TRUE(k.edit(1, r, /*gesture=*/4));
  EXPECT_TRUE(k.dirty());
  ASSERT_TRUE(k.edit(1, before, /*gesture=*/5));  // a second entry types the old value again
  EXPECT_FALSE(k.dirty());
  EXPECT_GE(k.undo_depth(), 2u);  // the steps stay undoable
  k.set_loop(false);
  EXPECT_TRUE(k.dirty());
  k.set_loop(true);
  EXPECT_FALSE(k.dirty());
  // A deleted key is an unsaved edit until the delete is undone.
  ASSERT_TRUE(k.remove(2));
  EXPECT_TRUE(k.dirty());
  ASSERT_TRUE(k.undo());
  EXPECT_FALSE(k.dirty());
  ASSERT_TRUE(k.save()) << k.error();
  EXPECT_EQ(read_file(file_), kThreeKeys);
}

// A cancelled entry's step is taken back whole: the value before it comes back bit for bit (not as the
// entry printed it), nothing is left to redo, and a step of another gesture is not taken.
TEST_F(LiveKeyframesUndoTest, ACancelledEntryTakesItsStepBack) {
  LiveKeyframes k(file_, log_);
  KeyRow r = k.rows()[1];
  r.degrees = 70.0f;
  ASSERT_TRUE(k.edit(1, r, /*gesture=*/2));  // an earlier drag
  r.translation.y = 45.0f;
  ASSERT_TRUE(k.edit(1, r, /*gesture=*/3));  // typed "45"
  r.translation.y = 0.1001f;                 // Esc: the old value written back as printed, not bit for bit
  ASSERT_TRUE(k.edit(1, r, /*gesture=*/3));
  EXPECT_FALSE(k.cancel_gesture(4));  // not the last step's gesture
  ASSERT_TRUE(k.cancel_gesture(3));
  EXPECT_EQ(k.rows()[1].translation.y, 0.1f);
  EXPECT_EQ(k.rows()[1].degrees, 70.0f);  // the drag before it stays
  EXPECT_EQ(k.undo_depth(), 1u);
  EXPECT_EQ(k.redo_depth(), 0u);
  EXPECT_EQ(k.undone(), 0u);
  EXPECT_FALSE(k.cancel_gesture(3));  // once
}

TEST_F(LiveKeyframesUndoTest, AReloadOverEditsIsUndone) {
  LiveKeyframes k(file_, log_);
  KeyRow r = k.rows()[0];
  r.time = 0.1f;
  ASSERT_TRUE(k.edit(0, r));
  std::string other = kThreeKeys;
  other.replace(other.find("\"time\": 4"), 9, "\"time\": 5");
  write(other);
  ASSERT_TRUE(k.reload());  // "Reload" chosen over the edits (or Revert)
  EXPECT_FALSE(k.dirty());
  EXPECT_FLOAT_EQ(k.rows()[0].time, 0.2f);
  ASSERT_TRUE(k.undo());
  EXPECT_TRUE(k.dirty());
  EXPECT_FLOAT_EQ(k.rows()[0].time, 0.1f);  // the edit is back
  EXPECT_FLOAT_EQ(k.clip().keys()[2].time, 4.0f);
  ASSERT_TRUE(k.save()) << k.error();
  std::string want = kThreeKeys;
  want.replace(want.find("\"time\": 0.2"), 11, "\"time\": 0.1");
  EXPECT_EQ(read_file(file_), want);
}

TEST_F(LiveKeyframesUndoTest, MoreThanAHundredSteps) {
  LiveKeyframes k(file_, log_);
  for (int i = 1; i <= 150; ++i) {
    KeyRow r = k.rows()[2];
    r.time = 4.0f + 0.25f * float(i);
    ASSERT_TRUE(k.edit(2, r));
  }
  EXPECT_EQ(k.undo_depth(), 150u);
  for (int i = 0; i < 150; ++i) ASSERT_TRUE(k.undo()) << i;
  EXPECT_FLOAT_EQ(k.rows()[2].time, 4.0f);
  EXPECT_FALSE(k.dirty());
  for (int i = 0; i < 150; ++i) ASSERT_TRUE(k.redo()) << i;
  EXPECT_FLOAT_EQ(k.rows()[2].time, 4.0f + 0.25f * 150.0f);
}

TEST_F(LiveKeyframesUndoTest, OneDragIsOneStep) {
  LiveKeyframes k(file_, log_);
  KeyRow r = k.rows()[1];
  for (int frame = 0; frame < 20; ++frame) {
    r.translation.x += 0.05f;
    ASSERT_TRUE(k.edit(1, r, /*gesture=*/7));
  }
  r.translation.z = 1.0f;
  ASSERT_TRUE(k.edit(1, r, /*gesture=*/8));  // the next drag
  EXPECT_EQ(k.undo_depth(), 2u);
  ASSERT_TRUE(k.undo());
  ASSERT_TRUE(k.undo());
  EXPECT_FLOAT_EQ(k.rows()[1].translation.x, 4.0f);
}

TEST_F(LiveKeyframesUndoTest, ARefusedSaveNamesTheRuleAndKeepsTheFile) {
  LiveKeyframes k(file_, log_);
  KeyRow r = k.rows()[2];
  r.time = 0.76f;
  EXPECT_FALSE(k.edit(2, r));
  EXPECT_FALSE(k.save());
  EXPECT_EQ(
      k.error(),
      "save: keyframes[2].time: must be greater than keyframes[1].time (0.76 <= 0.76) (nothing written)");
  EXPECT_NE(log_text().find("keyframes: save: keyframes[2].time: must be greater"), std::string::npos);
  EXPECT_EQ(read_file(file_), kThreeKeys);
  ASSERT_TRUE(k.undo());  // the invalid edit is a step too
  EXPECT_EQ(k.error(), "");
  ASSERT_TRUE(k.redo());
  EXPECT_NE(k.error().find("keyframes[2].time: must be greater"), std::string::npos) << k.error();
}

TEST_F(LiveKeyframesUndoTest, AddAfterWritesShortDecimalsThatPlayAsWritten) {
  LiveKeyframes k(file_, log_);
  ASSERT_TRUE(k.add_after(0));  // halfway between 0.2 and 0.76: 0.48, not 0.48000002
  ASSERT_TRUE(k.save()) << k.error();
  const std::string text = read_file(file_);
  const std::size_t at = text.find("{\"time\": 0.48, ");
  ASSERT_NE(at, std::string::npos) << text;
  const std::string key = text.substr(at, text.find('}', text.find("degrees", at)) - at);
  // Degrees to 0.01, the rest to 1e-4: no number in the new key has more than 4 decimals.
  for (std::size_t dot = key.find('.'); dot != std::string::npos; dot = key.find('.', dot + 1)) {
    std::size_t digits = 0;
    while (dot + 1 + digits < key.size() && std::isdigit(static_cast<unsigned char>(key[dot + 1 + digits])))
      ++digits;
    EXPECT_LE(digits, 4u) << key;
  }
  const qs::io::LoadResult back = qs::io::load_keyframes(file_);
  ASSERT_TRUE(back.clip);
  const auto& a = back.clip->keys()[1];
  const auto& b = k.clip().keys()[1];
  EXPECT_EQ(a.time, b.time);
  EXPECT_EQ(a.translation, b.translation);
  EXPECT_EQ(a.scale, b.scale);
  EXPECT_TRUE(qs::math::equal(a.rotation, b.rotation));
}

}  // namespace
