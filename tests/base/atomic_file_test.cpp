// Atomic file replacement: new contents appear whole, failures leave the old file and no temporary,
// and targets that are not regular files (links, devices, FIFOs, folders) are handled by what they are.
#include <fcntl.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "base/atomic_file.h"

#include "support/errors.h"
#include "support/files.h"

namespace qs::base {
namespace {

namespace fs = std::filesystem;

using test::read_file;

// The message of the runtime_error f throws, or "(no error)".
constexpr auto error_of = &test::error_of<std::runtime_error>;

class AtomicFile : public ::testing::Test {
 protected:
  static std::vector<std::string> entries(const fs::path& d) {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(d)) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }
  std::vector<std::string> entries() const { return entries(dir_); }
  const test::ScratchDir scratch_{"atomic"};
  const fs::path dir_ = scratch_.path();
};

TEST_F(AtomicFile, CreatesAndReplaces) {
  const fs::path f = dir_ / "a.txt";
  write_file_atomically(f, "first");
  EXPECT_EQ(read_file(f), "first");
  EXPECT_EQ(fs::status(f).permissions() & fs::perms::all,
            fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read | fs::perms::others_read);
  ::chmod(f.c_str(), 0600);
  write_file_atomically(f, "second, longer", Sync::Fast);
  EXPECT_EQ(read_file(f), "second, longer");
  EXPECT_EQ(fs::status(f).permissions() & fs::perms::all, fs::perms::owner_read | fs::perms::owner_write);
  EXPECT_EQ(entries().size(), 1u);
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
  const std::string err = error_of([&] { write_file_atomically(f, "a much longer replacement"); });
  ::setrlimit(RLIMIT_FSIZE, &old);
  std::signal(SIGXFSZ, handler);
  EXPECT_NE(err.find(f.string() + ": cannot write"), std::string::npos) << err;
  EXPECT_EQ(read_file(f), "original");
  EXPECT_EQ(entries().size(), 1u);
}

TEST_F(AtomicFile, DirectoriesAreRefusedAndLeftAlone) {
  const fs::path d = dir_ / "target";
  fs::create_directories(d / "inside");
  EXPECT_EQ(error_of([&] { write_file_atomically(d, "x"); }), d.string() + ": is a directory, not a file");
  EXPECT_TRUE(fs::is_directory(d / "inside"));
  EXPECT_EQ(entries(), std::vector<std::string>{"target"});
  // A link to a folder is refused the same way, and stays a link.
  fs::create_directory_symlink("target", dir_ / "link");
  EXPECT_EQ(error_of([&] { write_file_atomically(dir_ / "link", "x"); }),
            (dir_ / "link").string() + ": is a directory, not a file");
  EXPECT_TRUE(fs::is_symlink(dir_ / "link"));
  EXPECT_NE(error_of([&] { write_file_atomically(dir_ / "no" / "such" / "dir.txt", "x"); }), "(no error)");
}

TEST_F(AtomicFile, SocketsAreRefused) {
  const fs::path s = dir_ / "sock";
  const int fd = ::socket(AF_UNIX, SOCK_STREAM, 0);
  ASSERT_GE(fd, 0);
  sockaddr_un addr{};
  addr.sun_family = AF_UNIX;
  ASSERT_LT(s.string().size(), sizeof addr.sun_path);
  std::strcpy(addr.sun_path, s.c_str());
  ASSERT_EQ(::bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr), 0);
  EXPECT_EQ(error_of([&] { write_file_atomically(s, "x"); }),
            s.string() + ": is not a regular file, character device or FIFO; not replacing it");
  EXPECT_TRUE(fs::is_socket(s));
  ::close(fd);
}

TEST_F(AtomicFile, SymlinkStaysAndItsTargetIsReplaced) {
  fs::create_directories(dir_ / "real");
  const fs::path target = dir_ / "real" / "keys.json";
  write_file_atomically(target, "old");
  fs::create_symlink("real/keys.json", dir_ / "relative.json");     // relative to the link's folder
  fs::create_symlink(dir_ / "relative.json", dir_ / "chain.json");  // absolute, to another link
  write_file_atomically(dir_ / "relative.json", "via relative link");
  EXPECT_EQ(read_file(target), "via relative link");
  write_file_atomically(dir_ / "chain.json", "via two links", Sync::Fast);
  EXPECT_EQ(read_file(target), "via two links");
  EXPECT_TRUE(fs::is_symlink(dir_ / "relative.json"));
  EXPECT_TRUE(fs::is_symlink(dir_ / "chain.json"));
  EXPECT_EQ(fs::read_symlink(dir_ / "relative.json"), "real/keys.json");
  // The temporaries went next to the target (same file system as the rename) and are gone.
  EXPECT_EQ(entries(), (std::vector<std::string>{"chain.json", "real", "relative.json"}));
  EXPECT_EQ(entries(dir_ / "real"), std::vector<std::string>{"keys.json"});
}

TEST_F(AtomicFile, DanglingSymlinkCreatesItsTarget) {
  fs::create_symlink("made.txt", dir_ / "link.txt");
  write_file_atomically(dir_ / "link.txt", "new");
  EXPECT_TRUE(fs::is_symlink(dir_ / "link.txt"));
  EXPECT_EQ(read_file(dir_ / "made.txt"), "new");
}

TEST_F(AtomicFile, SymlinkLoopIsAnErrorAndLeavesNothing) {
  fs::create_symlink("b", dir_ / "a");
  fs::create_symlink("a", dir_ / "b");
  const std::string err = error_of([&] { write_file_atomically(dir_ / "a", "x"); });
  EXPECT_NE(err.find("Too many levels of symbolic links"), std::string::npos) << err;
  EXPECT_EQ(entries(), (std::vector<std::string>{"a", "b"}));
}

TEST_F(AtomicFile, FifoIsWrittenInPlace) {
  const fs::path fifo = dir_ / "pipe";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::string got;
  std::thread reader([&] { got = read_file(fifo); });
  const std::string big(300000, 'p');  // more than a pipe buffer: the writer must stream it
  write_file_atomically(fifo, big);
  reader.join();
  EXPECT_EQ(got, big);
  EXPECT_TRUE(fs::is_fifo(fifo));
  EXPECT_EQ(entries(), std::vector<std::string>{"pipe"});
}

TEST_F(AtomicFile, CharacterDeviceIsWrittenInPlace) {
  // A device node of our own (same numbers as /dev/null) where we may create one (root), otherwise
  // /dev/null itself, which an unprivileged test could not replace even if the writer tried.
  fs::path dev = dir_ / "null";
  if (::mknod(dev.c_str(), S_IFCHR | 0666, ::makedev(1, 3)) != 0) dev = "/dev/null";
  const fs::path link = dir_ / "out.png";
  fs::create_symlink(dev, link);
  write_file_atomically(link, "png bytes");
  write_file_atomically(dev, "png bytes", Sync::Fast);
  EXPECT_TRUE(fs::is_character_file(dev));
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_TRUE(fs::is_character_file(link));
  // A device that fails the write (/dev/full: ENOSPC) reports it and stays what it was.
  const std::string err = error_of([] { write_file_atomically("/dev/full", "x"); });
  EXPECT_EQ(err, "/dev/full: cannot write: No space left on device");
  EXPECT_TRUE(fs::is_character_file("/dev/full"));
}

TEST_F(AtomicFile, DevStdoutStreamsToThePipe) {
  int p[2];
  ASSERT_EQ(::pipe(p), 0);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    ::dup2(p[1], 1);
    ::close(p[0]);
    ::close(p[1]);
    try {
      write_file_atomically("/dev/stdout", "streamed\n");
    } catch (...) {
      ::_exit(3);
    }
    ::_exit(0);
  }
  ::close(p[1]);
  std::string got;
  char buf[256];
  for (ssize_t n; (n = ::read(p[0], buf, sizeof buf)) > 0;) got.append(buf, std::size_t(n));
  ::close(p[0]);
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << status;
  EXPECT_EQ(got, "streamed\n");
}

TEST_F(AtomicFile, NamesUpToTheFileSystemLimitWork) {
  for (std::size_t len : {239u, 243u, 244u, 250u, 255u}) {
    const fs::path f = dir_ / std::string(len, 'n');
    write_file_atomically(f, "one");
    write_file_atomically(f, "two");
    EXPECT_EQ(read_file(f), "two") << len;
    EXPECT_EQ(entries().size(), 1u) << len;
    fs::remove(f);
  }
  // A long name of two-byte characters: the temporary's shortened name ends on a whole character.
  std::string wide;
  while (wide.size() + 2 <= 255) wide += "\xC3\xA9";
  const std::string tmpl = detail::temporary_template(dir_, wide);
  const std::string tmp_name = fs::path(tmpl).filename().string();
  EXPECT_LE(tmp_name.size(), 255u);
  EXPECT_EQ(tmp_name.substr(tmp_name.size() - 11), ".tmp.XXXXXX");
  EXPECT_EQ((tmp_name.size() - 12) % 2, 0u) << tmp_name;
  write_file_atomically(dir_ / wide, "wide");
  EXPECT_EQ(read_file(dir_ / wide), "wide");
  EXPECT_EQ(entries().size(), 1u);
}

// Replaces the writer's system calls for one test and restores them afterwards.
class FakeCalls {
 public:
  FakeCalls() : saved_(detail::writer_calls()) {}
  ~FakeCalls() { detail::writer_calls() = saved_; }

 private:
  detail::WriterCalls saved_;
};

// What each call was made on, in order: "fsync <path>", "rename <from> <to>".
std::vector<std::string> g_log;
std::string fd_path(int fd) {
  return fs::read_symlink("/proc/self/fd/" + std::to_string(fd)).string();
}
int logging_fsync(int fd) {
  g_log.push_back("fsync " + fd_path(fd));
  return ::fsync(fd);
}
int logging_rename(const char* from, const char* to) {
  g_log.push_back(std::string("rename ") + from + " " + to);
  return ::rename(from, to);
}

TEST_F(AtomicFile, DurableSaveSyncsTheFileThenTheFolderAfterTheRename) {
  const fs::path f = dir_ / "doc.json";
  FakeCalls fake;
  detail::writer_calls().fsync = &logging_fsync;
  detail::writer_calls().rename = &logging_rename;
  g_log.clear();
  write_file_atomically(f, "durable");
  ASSERT_EQ(g_log.size(), 3u);
  const std::string tmp = g_log[0].substr(6);
  EXPECT_EQ(fs::path(tmp).parent_path(), dir_);
  EXPECT_EQ(fs::path(tmp).filename().string().rfind(".doc.json.tmp.", 0), 0u) << tmp;
  EXPECT_EQ(g_log[1], "rename " + tmp + " " + f.string());
  EXPECT_EQ(g_log[2], "fsync " + dir_.string());
  g_log.clear();
  write_file_atomically(f, "fast", Sync::Fast);
  ASSERT_EQ(g_log.size(), 1u);  // no fsync at all
  EXPECT_EQ(g_log[0].rfind("rename ", 0), 0u);
}

long failing_write(int, const void*, std::size_t) {
  errno = EIO;
  return -1;
}
long short_write(int fd, const void* data, std::size_t size) {
  return ::write(fd, data, size > 3 ? 3 : size);  // the writer must loop
}
int failing_fsync(int) {
  errno = EIO;
  return -1;
}
int failing_close(int fd) {
  ::close(fd);
  errno = EIO;
  return -1;
}
int failing_rename(const char*, const char*) {
  errno = EXDEV;
  return -1;
}
int g_fsyncs = 0;
int second_fsync_fails(int fd) {
  if (++g_fsyncs == 2) return failing_fsync(fd);
  return ::fsync(fd);
}

TEST_F(AtomicFile, EveryFailurePathKeepsTheOldFileAndLeavesNoTemporary) {
  const fs::path f = dir_ / "keep.txt";
  write_file_atomically(f, "original");
  struct Case {
    const char* message;
    std::function<void(detail::WriterCalls&)> inject;
  };
  const std::vector<Case> cases = {
      {"cannot write: Input/output error", [](auto& c) { c.write = &failing_write; }},
      {"cannot flush to disk: Input/output error", [](auto& c) { c.fsync = &failing_fsync; }},
      {"cannot write: Input/output error", [](auto& c) { c.close = &failing_close; }},
      {"cannot replace the file: Invalid cross-device link", [](auto& c) { c.rename = &failing_rename; }},
  };
  for (const Case& c : cases) {
    FakeCalls fake;
    c.inject(detail::writer_calls());
    EXPECT_EQ(error_of([&] { write_file_atomically(f, "replacement"); }), f.string() + ": " + c.message);
    EXPECT_EQ(read_file(f), "original") << c.message;
    EXPECT_EQ(entries(), std::vector<std::string>{"keep.txt"}) << c.message;
  }
  {
    FakeCalls fake;
    detail::writer_calls().write = &short_write;
    write_file_atomically(f, "written three bytes at a time");
    EXPECT_EQ(read_file(f), "written three bytes at a time");
  }
  {
    // The folder's fsync fails after the rename: the new file is in place, the error says so.
    FakeCalls fake;
    g_fsyncs = 0;
    detail::writer_calls().fsync = &second_fsync_fails;
    EXPECT_EQ(error_of([&] { write_file_atomically(f, "new"); }),
              f.string() + ": written, but its folder could not be flushed to disk: Input/output error");
    EXPECT_EQ(read_file(f), "new");
    EXPECT_EQ(entries(), std::vector<std::string>{"keep.txt"});
  }
}

}  // namespace
}  // namespace qs::base
