// Atomic file replacement: new contents appear whole, failures leave the old file and no temporary.
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <stdexcept>

#include <gtest/gtest.h>

#include "base/atomic_file.h"
#include "support/files.h"

namespace qs::base {
namespace {

namespace fs = std::filesystem;

class AtomicFile : public ::testing::Test {
 protected:
  const test::ScratchDir scratch_{"atomic"};
  const fs::path dir_ = scratch_.path();
};

TEST_F(AtomicFile, CreatesAndReplaces) {
  const fs::path f = dir_ / "a.txt";
  write_file_atomically(f, "first");
  EXPECT_EQ(test::read_file(f), "first");
  EXPECT_EQ(fs::status(f).permissions() & fs::perms::all,
            fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read | fs::perms::others_read);
  ::chmod(f.c_str(), 0600);
  write_file_atomically(f, "second, longer", Sync::Fast);
  EXPECT_EQ(test::read_file(f), "second, longer");
  EXPECT_EQ(fs::status(f).permissions() & fs::perms::all, fs::perms::owner_read | fs::perms::owner_write);
  EXPECT_EQ(scratch_.entry_count(), 1u);
}

TEST_F(AtomicFile, FailedWriteKeepsTheOldFile) {
  const fs::path f = dir_ / "keep.txt";
  write_file_atomically(f, "original");
  // Writes past 4 bytes fail (EFBIG), even as root.
  rlimit old{};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &old), 0);
  const auto handler = std::signal(SIGXFSZ, SIG_IGN);
  rlimit tiny = old;
  tiny.rlim_cur = 4;
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &tiny), 0);
  bool threw = false;
  try {
    write_file_atomically(f, "a much longer replacement");
  } catch (const std::runtime_error& e) {
    threw = true;
    EXPECT_NE(std::string(e.what()).find(f.string() + ": cannot write"), std::string::npos) << e.what();
  }
  ::setrlimit(RLIMIT_FSIZE, &old);
  std::signal(SIGXFSZ, handler);
  EXPECT_TRUE(threw);
  EXPECT_EQ(test::read_file(f), "original");
  EXPECT_EQ(scratch_.entry_count(), 1u);
}

TEST_F(AtomicFile, FailedRenameKeepsTheTargetAndNoTemporary) {
  const fs::path d = dir_ / "target";
  fs::create_directories(d / "inside");  // a non-empty directory where the file should go
  EXPECT_THROW(write_file_atomically(d, "x"), std::runtime_error);
  EXPECT_TRUE(fs::is_directory(d / "inside"));
  EXPECT_EQ(scratch_.entry_count(), 1u);
  EXPECT_THROW(write_file_atomically(dir_ / "no" / "such" / "dir.txt", "x"), std::runtime_error);
}

}  // namespace
}  // namespace qs::base
