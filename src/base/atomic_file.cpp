#include "base/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>

namespace qs::base {

void write_file_atomically(const std::filesystem::path& path, std::string_view bytes, Sync sync) {
  const std::string name = path.string();
  const std::filesystem::path dir = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  // A hidden temporary in the target's folder: rename() is atomic only within one file system.
  std::string tmp = (dir / ("." + path.filename().string() + ".tmp.XXXXXX")).string();
  const int fd = ::mkstemp(tmp.data());
  if (fd < 0) throw std::runtime_error(name + ": cannot create a temporary file: " + std::strerror(errno));
  auto fail = [&](const char* what) {
    const std::string reason = std::strerror(errno);
    ::close(fd);
    ::unlink(tmp.c_str());
    throw std::runtime_error(name + ": " + what + ": " + reason);
  };
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t w = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) fail("cannot write");
    done += static_cast<std::size_t>(w);
  }
  // mkstemp makes 0600: keep the replaced file's mode, or make an ordinary 0644 file.
  struct stat st;
  ::fchmod(fd, ::stat(name.c_str(), &st) == 0 ? (st.st_mode & 07777) : 0644);
  if (sync == Sync::Durable && ::fsync(fd) != 0) fail("cannot flush to disk");
  if (::close(fd) != 0) {
    const std::string reason = std::strerror(errno);
    ::unlink(tmp.c_str());
    throw std::runtime_error(name + ": cannot write: " + reason);
  }
  if (std::rename(tmp.c_str(), name.c_str()) != 0) {
    const std::string reason = std::strerror(errno);
    ::unlink(tmp.c_str());
    throw std::runtime_error(name + ": cannot replace the file: " + reason);
  }
}

}  // namespace qs::base
