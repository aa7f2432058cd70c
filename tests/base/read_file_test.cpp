// Bounded reading of input files: regular files only, FIFOs and devices refused without blocking,
// the size limit checked before reading.
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "base/read_file.h"

#include "support/files.h"

namespace qs::base {
namespace {

namespace fs = std::filesystem;

class ReadFile : public ::testing::Test {
 protected:
  // The error for reading p with the given limit, or "ok:" + the bytes.
  static std::string outcome(const fs::path& p, std::uintmax_t limit) {
    std::string error = "stale";
    const std::optional<std::string> bytes = read_regular_file(p, limit, error);
    return bytes ? "ok:" + *bytes : error;
  }
  const test::ScratchDir scratch_{"read"};
  const fs::path dir_ = scratch_.path();
};

TEST_F(ReadFile, RegularFileUpToTheLimit) {
  const fs::path f = dir_ / "f.bin";
  std::ofstream(f, std::ios::binary) << std::string("ab\0cd", 5);
  EXPECT_EQ(outcome(f, 5), std::string("ok:ab\0cd", 8));
  EXPECT_EQ(outcome(f, 4), "is larger than the 4 bytes limit");
  fs::create_symlink("f.bin", dir_ / "link");
  EXPECT_EQ(outcome(dir_ / "link", 100), std::string("ok:ab\0cd", 8));
  std::ofstream(dir_ / "empty");
  EXPECT_EQ(outcome(dir_ / "empty", 0), "ok:");
}

TEST_F(ReadFile, SparseHugeFileIsRefusedBeforeReading) {
  const fs::path f = dir_ / "huge";
  std::ofstream(f) << "x";
  fs::resize_file(f, std::uintmax_t(8) << 30);  // 8 GiB, sparse
  EXPECT_EQ(outcome(f, std::uintmax_t(1) << 30), "is larger than the 1 GiB limit");
}

TEST_F(ReadFile, NotRegularFilesAreRefusedWithoutBlocking) {
  const fs::path fifo = dir_ / "fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(outcome(fifo, 100), "is not a regular file");  // would block forever without O_NONBLOCK
  EXPECT_EQ(outcome("/dev/zero", 100), "is not a regular file");
  EXPECT_EQ(outcome(dir_, 100), "is a directory, not a file");
  EXPECT_EQ(outcome(dir_ / "missing", 100), "cannot read: No such file or directory");
}

TEST(ByteSizeText, PicksTheLargestExactUnit) {
  EXPECT_EQ(byte_size_text(64u << 20), "64 MiB");
  EXPECT_EQ(byte_size_text(1u << 30), "1 GiB");
  EXPECT_EQ(byte_size_text(1536), "1536 bytes");
  EXPECT_EQ(byte_size_text(2048), "2 KiB");
}

}  // namespace
}  // namespace qs::base
