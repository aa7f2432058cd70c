#include "base/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>

namespace qs::base {

namespace fs = std::filesystem;

namespace detail {

namespace {
long sys_write(int fd, const void* data, std::size_t size) {
  return ::write(fd, data, size);
}
}  // namespace

WriterCalls& writer_calls() {
  static WriterCalls calls{&sys_write, &::fsync, &::close, &::rename};
  return calls;
}

std::string temporary_template(const fs::path& dir, const std::string& name) {
  static constexpr std::string_view kSuffix = ".tmp.XXXXXX";
  const long limit = ::pathconf(dir.c_str(), _PC_NAME_MAX);
  const std::size_t name_max = limit > 0 ? std::size_t(limit) : 255;
  std::string base = name;
  if (1 + base.size() + kSuffix.size() > name_max) {
    base.resize(name_max - 1 - kSuffix.size());
    // Do not end on a partial UTF-8 sequence: back up to the last lead byte and drop it if its
    // sequence was cut.
    std::size_t lead = base.size();
    while (lead > 0 && (static_cast<unsigned char>(base[lead - 1]) & 0xC0) == 0x80) --lead;
    if (lead > 0 && static_cast<unsigned char>(base[lead - 1]) >= 0xC0) {
      const unsigned char c = static_cast<unsigned char>(base[lead - 1]);
      const std::size_t len = c >= 0xF0 ? 4 : c >= 0xE0 ? 3 : 2;
      if (base.size() - (lead - 1) < len) base.resize(lead - 1);
    }
  }
  return (dir / ("." + base + std::string(kSuffix))).string();
}

}  // namespace detail

namespace {

[[noreturn]] void fail(const std::string& name, const char* what, int err) {
  throw std::runtime_error(name + ": " + what + ": " + std::strerror(err));
}

// Writes every byte (retrying short writes and EINTR); false with errno set on failure.
bool write_all(int fd, std::string_view bytes) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const long w = detail::writer_calls().write(fd, bytes.data() + done, bytes.size() - done);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) {
      if (w == 0) errno = EIO;
      return false;
    }
    done += static_cast<std::size_t>(w);
  }
  return true;
}

// The path a chain of symlinks finally names (it may not exist yet: a dangling link creates its
// target). Relative link targets are relative to the link's folder.
fs::path resolve_links(const fs::path& path, const std::string& name) {
  fs::path p = path;
  for (int hops = 0; hops <= 40; ++hops) {
    struct stat st;
    if (::lstat(p.c_str(), &st) != 0 || !S_ISLNK(st.st_mode)) return p;
    char buf[PATH_MAX];
    const ssize_t n = ::readlink(p.c_str(), buf, sizeof buf);
    if (n < 0) fail(name, "cannot read the symbolic link", errno);
    if (std::size_t(n) == sizeof buf) fail(name, "cannot read the symbolic link", ENAMETOOLONG);
    const fs::path target(std::string(buf, std::size_t(n)));
    p = target.is_absolute() ? target : p.parent_path() / target;
  }
  fail(name, "cannot write", ELOOP);
}

// Character devices and FIFOs: there is nothing to replace, so the bytes go straight in (this is
// what makes `--out /dev/stdout | ...` stream). Opened through the given path, which also follows
// /proc's links for /dev/stdout.
void write_in_place(const std::string& name, std::string_view bytes) {
  const int fd = ::open(name.c_str(), O_WRONLY | O_CLOEXEC | O_NOCTTY);
  if (fd < 0) fail(name, "cannot open for writing", errno);
  if (!write_all(fd, bytes)) {
    const int err = errno;
    detail::writer_calls().close(fd);
    fail(name, "cannot write", err);
  }
  if (detail::writer_calls().close(fd) != 0) fail(name, "cannot write", errno);
}

// Closes and removes the temporary unless released (after a successful rename).
class Temporary {
 public:
  Temporary(std::string path, int fd) : path_(std::move(path)), fd_(fd) {}
  Temporary(const Temporary&) = delete;
  Temporary& operator=(const Temporary&) = delete;
  ~Temporary() {
    if (fd_ >= 0) detail::writer_calls().close(fd_);
    if (!path_.empty()) ::unlink(path_.c_str());
  }
  int fd() const { return fd_; }
  const std::string& path() const { return path_; }
  // close(2) releases the descriptor even when it reports an error, so it is never closed twice.
  int close() {
    const int r = detail::writer_calls().close(fd_);
    fd_ = -1;
    return r;
  }
  void keep() { path_.clear(); }

 private:
  std::string path_;
  int fd_;
};

// After the rename the new directory entry itself must reach the disk, or a crash can bring back
// the old file (or none). File systems that cannot sync a folder say EINVAL: nothing more to do.
void sync_folder(const std::string& name, const fs::path& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) fail(name, "written, but its folder cannot be opened to flush it to disk", errno);
  const int r = detail::writer_calls().fsync(fd);
  const int err = errno;
  ::close(fd);
  if (r != 0 && err != EINVAL) fail(name, "written, but its folder could not be flushed to disk", err);
}

void replace_file(const std::string& name, const fs::path& target, const struct stat* old,
                  std::string_view bytes, Sync sync) {
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  // A hidden temporary in the target's folder: rename() is atomic only within one file system.
  std::string tmp = detail::temporary_template(dir, target.filename().string());
  const int fd = ::mkstemp(tmp.data());
  if (fd < 0) fail(name, "cannot create a temporary file", errno);
  Temporary t(std::move(tmp), fd);
  if (!write_all(t.fd(), bytes)) fail(name, "cannot write", errno);
  // mkstemp makes 0600: keep the replaced file's mode (and, as root, its owner), or make 0644.
  ::fchmod(t.fd(), old ? (old->st_mode & 07777) : 0644);
  if (old && ::geteuid() == 0 && ::fchown(t.fd(), old->st_uid, old->st_gid) != 0) {
    // Not fatal: the contents are what matters; the file then belongs to root.
  }
  if (sync == Sync::Durable && detail::writer_calls().fsync(t.fd()) != 0)
    fail(name, "cannot flush to disk", errno);
  if (t.close() != 0) fail(name, "cannot write", errno);
  if (detail::writer_calls().rename(t.path().c_str(), target.c_str()) != 0)
    fail(name, "cannot replace the file", errno);
  t.keep();
  if (sync == Sync::Durable) sync_folder(name, dir);
}

}  // namespace

void write_file_atomically(const fs::path& path, std::string_view bytes, Sync sync) {
  const std::string name = path.string();
  struct stat st;
  // stat follows every link, so this is the type of what the name finally denotes.
  if (::stat(name.c_str(), &st) == 0) {
    if (S_ISCHR(st.st_mode) || S_ISFIFO(st.st_mode)) return write_in_place(name, bytes);
    if (S_ISDIR(st.st_mode)) throw std::runtime_error(name + ": is a directory, not a file");
    if (!S_ISREG(st.st_mode))
      throw std::runtime_error(name + ": is not a regular file, character device or FIFO; not replacing it");
    return replace_file(name, resolve_links(path, name), &st, bytes, sync);
  }
  if (errno != ENOENT) fail(name, "cannot write", errno);
  replace_file(name, resolve_links(path, name), nullptr, bytes, sync);
}

}  // namespace qs::base
