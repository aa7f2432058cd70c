// Memory per input byte (issue 11): load_keyframes must stay within 8x the file's size for any input
// within the 64 MiB limit. Each case runs in a child process whose address space is capped with
// setrlimit(RLIMIT_AS) at what it already uses plus 8x the file, so exceeding the budget fails the
// allocation and the test. Its own executable, so the limit cannot touch other tests.
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include <gtest/gtest.h>

#include "io/keyframes_json.h"

#if defined(__SANITIZE_ADDRESS__)
#define QS_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define QS_ASAN 1
#endif
#endif

namespace {

namespace fs = std::filesystem;

constexpr std::size_t kBudget = 8;  // bytes of address space per byte of input

// This process's virtual size in bytes (VmSize in /proc/self/status).
std::size_t vm_size() {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("VmSize:", 0) == 0) return std::stoull(line.substr(7)) * 1024;
  return 0;
}

struct Outcome {
  int status = -1;        // the child's exit status, or 128 + signal
  long peak_rss_kib = 0;  // ru_maxrss of the child
  char first_message[200] = {};
};

// Loads `file` in a child limited to its current size plus `extra` bytes (default: kBudget x the file).
Outcome load_with_budget(const fs::path& file, std::size_t extra = 0) {
  int pipe_fds[2];
  if (::pipe(pipe_fds) != 0) return {};
  if (extra == 0) extra = kBudget * fs::file_size(file);
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::close(pipe_fds[0]);
    const rlim_t limit = rlim_t(vm_size() + extra);
    const rlimit rl{limit, limit};
    if (::setrlimit(RLIMIT_AS, &rl) != 0) ::_exit(90);
    Outcome o;
    try {
      const qs::io::LoadResult r = qs::io::load_keyframes(file);
      const std::string first = r.diagnostics.empty() ? "(ok)" : r.diagnostics[0].to_string();
      std::snprintf(o.first_message, sizeof o.first_message, "%s", first.c_str());
      o.status = r.ok() ? 0 : 1;
    } catch (const std::bad_alloc&) {
      o.status = 77;  // over budget
    }
    const ssize_t w = ::write(pipe_fds[1], &o, sizeof o);
    ::_exit(w == ssize_t(sizeof o) ? 0 : 91);
  }
  ::close(pipe_fds[1]);
  Outcome o;
  const ssize_t got = ::read(pipe_fds[0], &o, sizeof o);
  ::close(pipe_fds[0]);
  int status = 0;
  rusage ru{};
  ::wait4(pid, &status, 0, &ru);
  if (got != ssize_t(sizeof o)) {
    o = Outcome{};
    o.status = WIFSIGNALED(status) ? 128 + WTERMSIG(status) : 200 + WEXITSTATUS(status);
  }
  o.peak_rss_kib = ru.ru_maxrss;
  return o;
}

class KeyframesMemory : public ::testing::Test {
 protected:
  void SetUp() override {
#ifdef QS_ASAN
    GTEST_SKIP() << "AddressSanitizer reserves terabytes of shadow address space: RLIMIT_AS cannot work";
#endif
    dir_ = fs::temp_directory_path() / ("qs_io_memory_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override {
    fs::remove_all(dir_);
  }

  // Writes head + repeat * n + tail with n as large as fits in `size` bytes.
  fs::path write(const std::string& name, const std::string& head, const std::string& repeat,
                 const std::string& tail, std::size_t size = qs::io::kMaxKeyframesFileBytes) {
    const fs::path p = dir_ / name;
    std::string text = head;
    const std::size_t n = (size - head.size() - tail.size()) / repeat.size();
    text.reserve(head.size() + n * repeat.size() + tail.size());
    for (std::size_t i = 0; i < n; ++i) text += repeat;
    text += tail;
    std::ofstream(p, std::ios::binary) << text;
    return p;
  }

  void expect_within_budget(const fs::path& p, int status, const std::string& message_start) {
    const Outcome o = load_with_budget(p);
    const double ratio = double(o.peak_rss_kib) * 1024.0 / double(fs::file_size(p));
    EXPECT_EQ(o.status, status) << p.filename() << ": 77 = bad_alloc under the " << kBudget
                                << "x limit, 128+ = killed by a signal";
    EXPECT_EQ(std::string(o.first_message).rfind(message_start, 0), 0u) << o.first_message;
    std::printf("%s: %zu bytes, peak RSS %.2fx the file\n", p.filename().c_str(),
                std::size_t(fs::file_size(p)), ratio);
  }
  fs::path dir_;
};

// The file: 64 MiB of [0,0,...] peaked at 3.77 GB. Now refused by shape at once.
TEST_F(KeyframesMemory, TopLevelArrayOfZeros) {
  const fs::path p = write("zeros.json", "[", "0,", "0]");
  expect_within_budget(p, 1, p.string() + ":1:1: must be an object, got an array");
}

// The densest tree an object can hold: two bytes per value, every one stored.
TEST_F(KeyframesMemory, ObjectHoldingArrayOfZeros) {
  const fs::path p = write("dense.json", "{\"keyframes\":[", "0,", "0]}");
  expect_within_budget(p, 1, p.string() + ":1:1: missing required field 'version'");
}

TEST_F(KeyframesMemory, ManyEmptyMembersAndContainers) {
  const fs::path a = write("members.json", "{", "\"\":0,", "\"\":0}", 16u << 20);
  expect_within_budget(a, 1, a.string() + ":1:1: missing required field 'version'");
  const fs::path b = write("empties.json", "{\"version\":1,\"keyframes\":[", "[],{},", "[]]}", 16u << 20);
  expect_within_budget(b, 1, b.string() + ":1:27: keyframes[0]: must be an object, got an array");
  const fs::path c = write("escapes.json", "{\"version\":1,\"k\":\"", "\\u00e9\\n", "\"}", 16u << 20);
  expect_within_budget(c, 1, c.string() + ":1:14: k: unknown field");
}

// The largest valid clips: every key kept, with and without a warning each.
TEST_F(KeyframesMemory, LargestValidClips) {
  auto keys = [&](const char* name, const char* quat) {
    std::string text = "{\"version\":1,\"keyframes\":[";
    text.reserve(qs::io::kMaxKeyframesFileBytes);
    char buf[128];
    for (std::size_t i = 0;; ++i) {  // times must increase: each key's time is its index
      const int n = std::snprintf(
          buf, sizeof buf,
          "%s{\"time\":%zu,\"translation\":[1,2,3],\"scale\":1,\"rotation\":{\"quaternion\":%s}}",
          i ? "," : "", i, quat);
      if (text.size() + std::size_t(n) + 2 > qs::io::kMaxKeyframesFileBytes) break;
      text.append(buf, std::size_t(n));
    }
    text += "]}";
    const fs::path p = dir_ / name;
    std::ofstream(p, std::ios::binary) << text;
    return p;
  };
  const fs::path clean = keys("clean.json", "[0,0,0,1]");
  expect_within_budget(clean, 0, "(ok)");
  const fs::path warned = keys("warned.json", "[0,0,0,1.0005]");
  expect_within_budget(warned, 0, warned.string() + ":1:");
}

// A file over the size limit is refused before any of it is read: with 1 MiB of address space to spare,
// reading the 64 MiB (sparse) file would fail with bad_alloc (status 77) instead.
TEST_F(KeyframesMemory, FileOverTheSizeLimitIsRefusedUnread) {
  const fs::path p = dir_ / "huge.json";
  { std::ofstream(p) << " "; }
  fs::resize_file(p, qs::io::kMaxKeyframesFileBytes + 1);  // sparse: costs no disk
  const Outcome o = load_with_budget(p, std::size_t(1) << 20);
  EXPECT_EQ(o.status, 1) << "77 = bad_alloc: the file was read";
  EXPECT_EQ(std::string(o.first_message), p.string() + ": file is too large (the limit is 64 MiB)");
}

}  // namespace
