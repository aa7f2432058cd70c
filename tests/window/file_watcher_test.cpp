// FileWatcher on real temporary files: in-place rewrites, replacement by rename, deletion, throttling,
// and a file still being written. A change is reported at the first check that finds the same state as
// the check before it, so with interval 0 a change shows on the second poll.
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "app/core/file_watcher.h"

namespace {

namespace fs = std::filesystem;
using qs::app::FileWatcher;
using namespace std::chrono_literals;

class FileWatcherTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("qs_watch_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    file_ = dir_ / "keys.json";
    write(file_, "one");
  }
  void TearDown() override { fs::remove_all(dir_); }
  static void write(const fs::path& p, const std::string& text) {
    std::ofstream(p, std::ios::binary | std::ios::trunc) << text;
  }
  fs::path dir_, file_;
};

// Polls every 10 ms for up to `limit`; returns how long it took to see a change, or limit + 1 ms.
std::chrono::milliseconds time_to_notice(FileWatcher& w, std::chrono::milliseconds limit) {
  const auto start = FileWatcher::Clock::now();
  while (FileWatcher::Clock::now() - start <= limit) {
    if (w.poll())
      return std::chrono::duration_cast<std::chrono::milliseconds>(FileWatcher::Clock::now() - start);
    std::this_thread::sleep_for(10ms);
  }
  return limit + 1ms;
}

TEST_F(FileWatcherTest, QuietFileIsNoChange) {
  FileWatcher w(file_, 0ms);
  EXPECT_FALSE(w.poll());
  std::this_thread::sleep_for(20ms);
  EXPECT_FALSE(w.poll());
}

TEST_F(FileWatcherTest, SeesAnInPlaceRewriteWithinHalfASecond) {
  FileWatcher w(file_);
  write(file_, "two, longer");
  EXPECT_LT(time_to_notice(w, 500ms), 500ms);
  EXPECT_FALSE(w.poll(FileWatcher::Clock::now() + 1s));  // reported once
}

TEST_F(FileWatcherTest, SeesASameSizeRewrite) {
  FileWatcher w(file_, 0ms);
  std::this_thread::sleep_for(20ms);  // let the clock tick past the first write's mtime
  write(file_, "two");
  EXPECT_FALSE(w.poll());  // seen, not settled yet
  EXPECT_TRUE(w.poll());
}

TEST_F(FileWatcherTest, SeesReplacementByRename) {
  FileWatcher w(file_, 0ms);
  const fs::path tmp = dir_ / "keys.json.tmp";
  write(tmp, "new");
  fs::rename(tmp, file_);
  EXPECT_FALSE(w.poll());
  EXPECT_TRUE(w.poll());
  EXPECT_FALSE(w.poll());
}

TEST_F(FileWatcherTest, SeesDeletionAndReturn) {
  FileWatcher w(file_, 0ms);
  fs::remove(file_);
  EXPECT_FALSE(w.poll());
  EXPECT_TRUE(w.poll());
  EXPECT_FALSE(w.poll());
  write(file_, "back");
  EXPECT_FALSE(w.poll());
  EXPECT_TRUE(w.poll());
}

TEST_F(FileWatcherTest, ChecksAtMostOncePerInterval) {
  const auto t0 = FileWatcher::Clock::now();
  FileWatcher w(file_, 100ms);
  write(file_, "changed!");
  EXPECT_FALSE(w.poll(t0 + 50ms));   // too soon: the file is not even looked at
  EXPECT_FALSE(w.poll(t0 + 150ms));  // first look: changed, not settled
  EXPECT_FALSE(w.poll(t0 + 200ms));  // too soon again
  EXPECT_TRUE(w.poll(t0 + 300ms));
}

TEST_F(FileWatcherTest, WaitsWhileTheFileIsStillBeingWritten) {
  FileWatcher w(file_, 0ms);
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
  FileWatcher w(file_, 0ms);
  write(file_, "written by the program itself");
  w.rebaseline();
  EXPECT_FALSE(w.poll());
}

TEST_F(FileWatcherTest, MissingFileAtStartIsNotAChangeUntilItAppears) {
  const fs::path missing = dir_ / "later.json";
  FileWatcher w(missing, 0ms);
  EXPECT_FALSE(w.poll());
  write(missing, "{}");
  EXPECT_FALSE(w.poll());
  EXPECT_TRUE(w.poll());
}

}  // namespace
