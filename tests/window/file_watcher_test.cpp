// FileWatcher on real temporary files with a synthetic clock: in-place rewrites, replacement by rename,
// deletion, throttling, and a file still being written. A change is reported at the first check that
// finds the same state as the check before it, so a change shows on the second check after it.
#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "app/core/file_watcher.h"
#include "support/files.h"

namespace {

namespace fs = std::filesystem;
using qs::app::FileWatcher;
using namespace std::chrono_literals;

class FileWatcherTest : public ::testing::Test {
 protected:
  void SetUp() override {
    file_ = dir_.path() / "keys.json";
    write(file_, "one");
  }
  static void write(const fs::path& p, const std::string& text) {
    std::ofstream(p, std::ios::binary | std::ios::trunc) << text;
  }
  // A watcher whose "now" is now_, moved by the test only.
  FileWatcher watcher(const fs::path& p, std::chrono::milliseconds interval) {
    return FileWatcher(p, interval, [this] { return now_; });
  }
  qs::test::ScratchDir dir_{std::string("watch_") +
                            ::testing::UnitTest::GetInstance()->current_test_info()->name()};
  fs::path file_;
  FileWatcher::Clock::time_point now_{};  // the synthetic clock: starts at the epoch
};

TEST_F(FileWatcherTest, QuietFileIsNoChange) {
  FileWatcher w = watcher(file_, 0ms);
  EXPECT_FALSE(w.poll());
  now_ += 1h;
  EXPECT_FALSE(w.poll());
}

TEST_F(FileWatcherTest, SeesAnInPlaceRewriteAtTheSecondCheck) {
  FileWatcher w = watcher(file_, qs::app::kWatchInterval);
  write(file_, "two, longer");
  now_ += 100ms;
  EXPECT_FALSE(w.poll());  // first check: changed, not settled yet
  now_ += 100ms;
  EXPECT_TRUE(w.poll());  // 200 ms after the write
  now_ += 1s;
  EXPECT_FALSE(w.poll());  // reported once
}

TEST_F(FileWatcherTest, SeesASameSizeRewrite) {
  FileWatcher w = watcher(file_, 0ms);
  const fs::file_time_type before = fs::last_write_time(file_);
  write(file_, "two");
  fs::last_write_time(file_, before + 1s);  // only the mtime tells the two versions apart
  EXPECT_FALSE(w.poll());                   // seen, not settled yet
  EXPECT_TRUE(w.poll());
}

TEST_F(FileWatcherTest, SeesReplacementByRename) {
  FileWatcher w = watcher(file_, 0ms);
  const fs::path tmp = dir_.path() / "keys.json.tmp";
  write(tmp, "new");
  fs::rename(tmp, file_);
  EXPECT_FALSE(w.poll());
  EXPECT_TRUE(w.poll());
  EXPECT_FALSE(w.poll());
}

TEST_F(FileWatcherTest, SeesDeletionAndReturn) {
  FileWatcher w = watcher(file_, 0ms);
  fs::remove(file_);
  EXPECT_FALSE(w.poll());
  EXPECT_TRUE(w.poll());
  EXPECT_FALSE(w.poll());
  write(file_, "back");
  EXPECT_FALSE(w.poll());
  EXPECT_TRUE(w.poll());
}

TEST_F(FileWatcherTest, ChecksAtMostOncePerInterval) {
  FileWatcher w = watcher(file_, 100ms);
  const auto t0 = now_;
  write(file_, "changed!");
  EXPECT_FALSE(w.poll(t0 + 50ms));   // too soon: the file is not even looked at
  EXPECT_FALSE(w.poll(t0 + 150ms));  // first look: changed, not settled
  EXPECT_FALSE(w.poll(t0 + 200ms));  // too soon again
  EXPECT_TRUE(w.poll(t0 + 300ms));
}

TEST_F(FileWatcherTest, PollWithoutATimeAsksTheTimeSource) {
  FileWatcher w = watcher(file_, 100ms);
  write(file_, "changed!");
  now_ += 50ms;
  EXPECT_FALSE(w.poll());  // too soon
  now_ += 50ms;
  EXPECT_FALSE(w.poll());  // 100 ms: first look
  now_ += 99ms;
  EXPECT_FALSE(w.poll());  // too soon
  now_ += 1ms;
  EXPECT_TRUE(w.poll());
}

TEST_F(FileWatcherTest, WaitsWhileTheFileIsStillBeingWritten) {
  FileWatcher w = watcher(file_, 0ms);
  std::ofstream out(file_, std::ios::binary | std::ios::trunc);  // an editor rewriting in place
  out << "{\"version\": 1," << std::flush;
  EXPECT_FALSE(w.poll());
  out << " \"keyframes\": [" << std::flush;
  EXPECT_FALSE(w.poll());  // grew since the last check: not read half-written
  out << "]}" << std::flush;
  out.close();
  EXPECT_FALSE(w.poll());
  EXPECT_TRUE(w.poll());  // unchanged since the last check: settled
  EXPECT_FALSE(w.poll());
}

TEST_F(FileWatcherTest, RebaselineForgetsOwnWrites) {
  FileWatcher w = watcher(file_, 0ms);
  write(file_, "written by the program itself");
  w.rebaseline();
  EXPECT_FALSE(w.poll());
  EXPECT_FALSE(w.poll());
}

TEST_F(FileWatcherTest, RebaselineRestartsTheInterval) {
  FileWatcher w = watcher(file_, 100ms);
  now_ += 1s;
  write(file_, "written by the program itself");
  w.rebaseline();  // at 1 s
  write(file_, "then changed by someone else");
  EXPECT_FALSE(w.poll(now_ + 50ms));   // too soon after the rebaseline
  EXPECT_FALSE(w.poll(now_ + 100ms));  // first look
  EXPECT_TRUE(w.poll(now_ + 200ms));
}

TEST_F(FileWatcherTest, MissingFileAtStartIsNotAChangeUntilItAppears) {
  const fs::path missing = dir_.path() / "later.json";
  FileWatcher w = watcher(missing, 0ms);
  EXPECT_FALSE(w.poll());
  write(missing, "{}");
  EXPECT_FALSE(w.poll());
  EXPECT_TRUE(w.poll());
}

}  // namespace
