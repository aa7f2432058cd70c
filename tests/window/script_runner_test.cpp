// The --script-window runner (app/core/script_runner.h) against a recording target: steps run once, in
// the order given, when their frame has been presented; iconify= holds the window minimised for its
// milliseconds and then restores it; move= walks for exactly its frames.
#include <chrono>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "app/core/script_runner.h"
#include "app/core/window_script.h"

namespace {

using namespace std::chrono_literals;
using qs::app::Key;
using qs::app::ScriptRunner;

struct Recorder final : qs::app::ScriptTarget {
  std::vector<std::string> calls;
  void resize(int w, int h) override {
    calls.push_back("resize " + std::to_string(w) + "x" + std::to_string(h));
  }
  void iconify() override { calls.push_back("iconify"); }
  void restore() override { calls.push_back("restore"); }
  void press(Key k) override { calls.push_back(std::string("key ") + qs::app::key_name(k)); }
  void focus(const qs::app::FieldRequest& f) override {
    calls.push_back("focus " + std::to_string(f.key) + " " + qs::app::key_field_name(f.field));
  }
  void edit(const qs::app::FieldRequest& f) override {
    calls.push_back("edit " + std::to_string(f.key) + " " + qs::app::key_field_name(f.field) + " " +
                    std::to_string(f.value));
  }
  void answer(qs::app::PromptAnswer a) override {
    calls.push_back(a == qs::app::PromptAnswer::kSave ? "answer save" : "answer other");
  }
  void close() override { calls.push_back("close"); }
};

using Calls = std::vector<std::string>;
const ScriptRunner::Clock::time_point t0{};

TEST(ScriptRunner, RunsDueStepsOnceInTheGivenOrder) {
  ScriptRunner r(qs::app::parse_script("3:key=C,3:640x480,3:key=F2,7:restore,7:key=Escape"), nullptr);
  Recorder rec;
  r.run_due(2, t0, rec);
  EXPECT_EQ(rec.calls, Calls{});
  r.run_due(3, t0, rec);
  EXPECT_EQ(rec.calls, (Calls{"key C", "resize 640x480", "key F2"}));
  r.run_due(3, t0, rec);  // nothing runs twice
  r.run_due(6, t0, rec);
  EXPECT_EQ(rec.calls.size(), 3u);
  EXPECT_FALSE(r.finished());
  r.run_due(50, t0, rec);  // a frame past several steps runs them all, still in order
  EXPECT_EQ(rec.calls, (Calls{"key C", "resize 640x480", "key F2", "restore", "key Escape"}));
  EXPECT_TRUE(r.finished());
}

TEST(ScriptRunner, RunsTheEditorsStepsInOrder) {
  ScriptRunner r(qs::app::parse_script("2:focus=1.translation.y,2:key=Escape,3:edit=0.time=0.5,4:key=Ctrl+Z,"
                                       "5:answer=save,6:close"),
                 nullptr);
  Recorder rec;
  for (std::uint64_t f = 0; f <= 6; ++f) r.run_due(f, t0, rec);
  EXPECT_EQ(rec.calls, (Calls{"focus 1 translation.y", "key Escape", "edit 0 time 0.500000", "key Ctrl+Z",
                              "answer save", "close"}));
  EXPECT_TRUE(r.finished());
}

TEST(ScriptRunner, IconifyHoldsMinimisedUntilItsTimeIsUp) {
  ScriptRunner r(qs::app::parse_script("5:iconify=400"), nullptr);
  Recorder rec;
  EXPECT_FALSE(r.holds_minimised());
  EXPECT_DOUBLE_EQ(r.minimised_wait(t0, 0.25, rec), 0.25);  // minimised by the user: the full wait
  r.run_due(5, t0, rec);
  EXPECT_EQ(rec.calls, Calls{"iconify"});
  EXPECT_TRUE(r.holds_minimised());
  EXPECT_DOUBLE_EQ(r.minimised_wait(t0 + 100ms, 0.25, rec), 0.25);  // 300 ms left: capped
  EXPECT_NEAR(r.minimised_wait(t0 + 300ms, 0.25, rec), 0.1, 1e-9);  // wakes when the hold ends
  EXPECT_TRUE(r.holds_minimised());
  EXPECT_EQ(rec.calls, Calls{"iconify"});
  EXPECT_DOUBLE_EQ(r.minimised_wait(t0 + 400ms, 0.25, rec), 0.0);  // over: restored, no wait
  EXPECT_FALSE(r.holds_minimised());
  EXPECT_EQ(rec.calls, (Calls{"iconify", "restore"}));
}

TEST(ScriptRunner, RestoreEndsTheHoldEarly) {
  ScriptRunner r(qs::app::parse_script("2:iconify=600000,4:restore"), nullptr);
  Recorder rec;
  r.run_due(2, t0, rec);
  EXPECT_TRUE(r.holds_minimised());
  r.run_due(4, t0 + 10ms, rec);
  EXPECT_FALSE(r.holds_minimised());
  EXPECT_EQ(rec.calls, (Calls{"iconify", "restore"}));
}

TEST(ScriptRunner, MoveWalksForExactlyItsFrames) {
  ScriptRunner r(qs::app::parse_script("10:move=3"), nullptr);
  Recorder rec;
  r.run_due(9, t0, rec);
  EXPECT_FALSE(r.moving(9));
  r.run_due(10, t0, rec);
  EXPECT_EQ(rec.calls, Calls{});  // the camera's business, not the window's
  EXPECT_TRUE(r.moving(10));
  EXPECT_TRUE(r.moving(12));
  EXPECT_FALSE(r.moving(13));
}

TEST(ScriptRunner, LogsEachStep) {
  std::FILE* log = std::tmpfile();
  ASSERT_NE(log, nullptr);
  ScriptRunner r(qs::app::parse_script("1:320x200,1:key=[,1:move=2,1:iconify=50"), log);
  Recorder rec;
  r.run_due(1, t0, rec);
  r.minimised_wait(t0 + 50ms, 0.25, rec);
  std::rewind(log);
  std::string text;
  char buf[256];
  while (std::fgets(buf, sizeof buf, log)) text += buf;
  std::fclose(log);
  EXPECT_EQ(text,
            "window: script: resize to 320x200\n"
            "window: script: key [\n"
            "window: script: move forward for 2 frames\n"
            "window: script: iconify for 50 ms\n"
            "window: script: restore\n");
}

}  // namespace
