// The window's editor session (app/core/editor_session.h) on real files with a watcher that checks at
// every poll: a change on disk reloads (or is rejected) into the report, a change while the table holds
// unsaved edits becomes the Reload / Keep mine conflict, and the clock follows every new clip.
#include <chrono>
#include <cstdio>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "app/core/editor_session.h"
#include "app/core/live_keyframes.h"
#include "app/core/window_report.h"
#include "app/core/window_state.h"
#include "support/files.h"
#include "support/keyframe_texts.h"

namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using qs::app::EditorSession;
using qs::app::LiveKeyframes;
using qs::app::WindowReport;
using qs::app::WindowState;

const char* kThreeKeys = R"({"version": 1, "loop": true, "keyframes": [
  {"time": 0, "translation": [0, 0, 0], "scale": 1, "rotation": {"axis": [0, 1, 0], "degrees": 0}},
  {"time": 2, "translation": [4, 0, 0], "scale": 2, "rotation": {"axis": [0, 1, 0], "degrees": 90}},
  {"time": 4, "translation": [4, 4, 0], "scale": 1, "rotation": {"axis": [1, 0, 0], "degrees": 60}}]}
)";
const char* const kTwoKeys = qs::test::kTwoKeysJson;
// Line 2: a string where the time must be a number.
const char* kInvalid = R"({"version": 1, "keyframes": [
  {"time": "two", "translation": [0, 0, 0], "scale": 1, "rotation": {"axis": [0, 1, 0], "degrees": 0}}]}
)";

class EditorSessionTest : public ::testing::Test {
 protected:
  void SetUp() override {
    file_ = dir_.path() / "keys.json";
    write(file_, kThreeKeys);
  }
  void TearDown() override { std::fclose(log_); }
  static void write(const fs::path& p, const std::string& text) {
    std::ofstream(p, std::ios::binary | std::ios::trunc) << text;
  }
  // A session whose watcher checks at every poll (a change shows at the second poll after it).
  EditorSession session(LiveKeyframes& keys) {
    return EditorSession(keys, log_, 0ms, [] { return qs::app::FileWatcher::Clock::time_point{}; });
  }
  WindowState state_at(LiveKeyframes& keys, float t) {
    WindowState s;
    qs::app::follow_clip(s, keys.clip());
    s.clock.seek(t);
    return s;
  }
  qs::test::ScratchDir dir_{std::string("editor_") +
                            ::testing::UnitTest::GetInstance()->current_test_info()->name()};
  fs::path file_;
  std::FILE* log_ = std::tmpfile();
  WindowReport report_;
};

TEST_F(EditorSessionTest, AChangeOnDiskReloadsIntoTheReportAndTheClockFollows) {
  LiveKeyframes keys(file_, log_);
  EditorSession s = session(keys);
  WindowState state = state_at(keys, 3.0f);
  EXPECT_FALSE(s.poll(state, 1, report_));
  write(file_, kTwoKeys);
  EXPECT_FALSE(s.poll(state, 5, report_));  // changed, not settled yet
  EXPECT_TRUE(s.poll(state, 6, report_));
  ASSERT_EQ(report_.reloads.size(), 1u);
  EXPECT_EQ(report_.reloads[0].frame, 6u);
  EXPECT_EQ(report_.reloads[0].keys, 2u);
  EXPECT_FLOAT_EQ(static_cast<float>(report_.reloads[0].animation_time), 3.0f);
  EXPECT_TRUE(report_.rejections.empty());
  EXPECT_FLOAT_EQ(state.clock.time(), 3.0f);  // poll alone leaves the clock (the snapshot comes first)
  s.follow_clip(state);
  EXPECT_FLOAT_EQ(state.clock.time(), 1.0f);  // the new clip ends at 1 s and does not loop
  EXPECT_FALSE(s.poll(state, 7, report_));
  EXPECT_EQ(report_.reloads.size(), 1u);
}

TEST_F(EditorSessionTest, AnInvalidFileIsARejectionAndTheOldClipPlays) {
  LiveKeyframes keys(file_, log_);
  EditorSession s = session(keys);
  WindowState state = state_at(keys, 1.0f);
  write(file_, kInvalid);
  EXPECT_FALSE(s.poll(state, 2, report_));
  EXPECT_TRUE(s.poll(state, 3, report_));
  EXPECT_TRUE(report_.reloads.empty());
  ASSERT_EQ(report_.rejections.size(), 1u);
  EXPECT_EQ(report_.rejections[0].keys, 3u);  // the clip still playing
  ASSERT_EQ(report_.rejections[0].errors.size(), 1u);
  EXPECT_EQ(report_.rejections[0].errors[0].line, 2);
  EXPECT_EQ(keys.clip().size(), 3u);
}

TEST_F(EditorSessionTest, UnsavedEditsTurnAChangeIntoAConflictUntilReloadIsChosen) {
  LiveKeyframes keys(file_, log_);
  EditorSession s = session(keys);
  WindowState state = state_at(keys, 1.0f);
  qs::app::KeyRow row = keys.rows()[1];
  row.translation.x = 9.0f;
  ASSERT_TRUE(keys.edit(1, row));
  write(file_, kTwoKeys);
  EXPECT_FALSE(s.poll(state, 2, report_));
  EXPECT_FALSE(s.poll(state, 3, report_));  // seen, but not reloaded
  EXPECT_TRUE(state.disk_conflict);
  EXPECT_NE(state.status.find("file changed on disk"), std::string::npos) << state.status;
  EXPECT_TRUE(keys.dirty());
  EXPECT_EQ(keys.clip().size(), 3u);
  EXPECT_FLOAT_EQ(keys.rows()[1].translation.x, 9.0f);
  for (int frame = 4; frame < 8; ++frame) EXPECT_FALSE(s.poll(state, frame, report_));  // kept mine so far
  EXPECT_TRUE(report_.reloads.empty());
  state.want_reload = true;  // the overlay's Reload
  EXPECT_TRUE(s.poll(state, 8, report_));
  EXPECT_FALSE(state.disk_conflict);
  EXPECT_FALSE(state.want_reload);
  ASSERT_EQ(report_.reloads.size(), 1u);
  EXPECT_EQ(report_.reloads[0].keys, 2u);
  EXPECT_FALSE(keys.dirty());
}

TEST_F(EditorSessionTest, TheClockFollowsAnEditedClip) {
  LiveKeyframes keys(file_, log_);
  EditorSession s = session(keys);
  WindowState state = state_at(keys, 3.0f);
  qs::app::KeyRow last = keys.rows()[2];
  last.time = 6.0f;
  ASSERT_TRUE(keys.edit(2, last));
  EXPECT_FALSE(s.poll(state, 1, report_));  // an edit is no reload
  state.clock.seek(5.0);
  EXPECT_FLOAT_EQ(state.clock.time(), 1.0f);  // still the 4 s loop
  s.follow_clip(state);
  EXPECT_FLOAT_EQ(state.clock.time(), 1.0f);  // its time kept
  state.clock.seek(5.0);
  EXPECT_FLOAT_EQ(state.clock.time(), 5.0f);  // the 6 s loop now
}

TEST_F(EditorSessionTest, TheWatcherFollowsASaveToTheUserCopy) {
  const fs::path copy = dir_.path() / "copy.json";
  LiveKeyframes keys(file_, log_);
  keys.set_save_path(copy);
  EditorSession s = session(keys);
  WindowState state = state_at(keys, 0.0f);
  qs::app::KeyRow row = keys.rows()[1];
  row.scale.x = 3.0f;
  ASSERT_TRUE(keys.edit(1, row));
  ASSERT_TRUE(keys.save());
  ASSERT_EQ(keys.path(), copy);
  EXPECT_FALSE(s.poll(state, 1, report_));
  EXPECT_EQ(s.watcher().path(), copy);
  write(file_, kTwoKeys);  // the original is not watched any more
  EXPECT_FALSE(s.poll(state, 2, report_));
  EXPECT_FALSE(s.poll(state, 3, report_));
  write(copy, kTwoKeys);
  EXPECT_FALSE(s.poll(state, 4, report_));
  EXPECT_TRUE(s.poll(state, 5, report_));
  ASSERT_EQ(report_.reloads.size(), 1u);
  EXPECT_EQ(report_.reloads[0].keys, 2u);
}

// The editor's requests (keys, buttons, prompt, script): scripted edits as one undo step each, undo and
// redo with the status line, Ctrl+S; a refused save replaces a stale "saved ..." with the rule; the
// prompt's Save quits only once written; a quaternion field renormalizes.
TEST_F(EditorSessionTest, ActOnTheEditorsRequests) {
  LiveKeyframes keys(file_, log_);
  EditorSession s = session(keys);
  WindowState state = state_at(keys, 0.0f);
  using qs::app::KeyField;
  state.field_edits.push_back({1, KeyField::kTime, 2.5f});
  state.field_edits.push_back({1, KeyField::kScale, 0.5f});
  s.act(state);
  EXPECT_TRUE(state.unsaved_edits);
  EXPECT_EQ(keys.rows()[1].time, 2.5f);
  EXPECT_EQ(keys.rows()[1].scale, glm::vec3(0.5f));
  EXPECT_EQ(keys.undo_depth(), 2u);
  state.want_undo = true;
  s.act(state);
  EXPECT_EQ(state.status, "undo (1 more)");
  EXPECT_EQ(keys.rows()[1].scale, glm::vec3(2.0f));
  state.want_save = true;
  s.act(state);
  EXPECT_EQ(state.status, "saved " + file_.string());
  EXPECT_FALSE(state.unsaved_edits);
  qs::app::KeyRow zero_axis = keys.rows()[0];
  zero_axis.axis = glm::vec3(0.0f);
  EXPECT_FALSE(keys.edit(0, zero_axis));  // in the table: an error after the save
  s.act(state);
  EXPECT_EQ(state.status, "");  // the stale "saved ..." went; the strip shows the error
  state.want_undo = true;
  s.act(state);
  state.field_edits.push_back({2, KeyField::kTime, 2.5f});  // == key 1's time: not a valid clip
  state.want_save = true;
  s.act(state);
  EXPECT_EQ(state.status,
            "save: keyframes[2].time: must be greater than keyframes[1].time (2.5 <= 2.5) (nothing written)");
  EXPECT_TRUE(state.unsaved_edits);
  // The prompt's Save with the keys still invalid: refused, the window stays; after undo it quits.
  qs::app::request_quit(state, qs::app::ExitReason::kQuit);
  qs::app::answer_prompt(state, qs::app::PromptAnswer::kSave);
  s.act(state);
  EXPECT_FALSE(state.want_quit);
  state.want_undo = true;
  s.act(state);
  qs::app::request_quit(state, qs::app::ExitReason::kQuit);
  EXPECT_FALSE(state.quit.prompt);  // undone back to the saved state: nothing to ask
  EXPECT_TRUE(state.want_quit);
  state.field_edits.push_back({0, KeyField::kQuaternionW, 0.0f});  // (0, 0, 0, 1) -> length 0: refused
  state.field_edits.push_back({0, KeyField::kQuaternionX, 1.0f});  // (1, 0, 0, 1) -> 90 degrees about x
  state.field_edits.push_back({7, KeyField::kTime, 1.0f});         // no such key
  s.act(state);
  EXPECT_EQ(keys.rows()[0].axis, glm::vec3(1.0f, 0.0f, 0.0f));
  EXPECT_NEAR(keys.rows()[0].degrees, 90.0f, 1e-4f);
  EXPECT_EQ(state.status, "edit: there is no key 7");
}

}  // namespace
