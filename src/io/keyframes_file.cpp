// File side of the keyframes format: bounded reading and atomic saving.
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>
#include <system_error>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "io/keyframes_json.h"

namespace qs::io {

namespace {

LoadResult file_error(const std::string& name, std::string message) {
  LoadResult r;
  r.diagnostics.push_back({name, 0, 0, "", std::move(message), false});
  return r;
}

std::string mib(std::uintmax_t bytes) {
  return std::to_string(bytes >> 20) + " MiB";
}

}  // namespace

LoadResult load_keyframes(const std::filesystem::path& path) {
  const std::string name = path.string();
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    return file_error(name, "is a directory, not a keyframes file");
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  const std::string too_big = "file is too large (the limit is " + mib(kMaxKeyframesFileBytes) + ")";
  if (!ec && size > kMaxKeyframesFileBytes) return file_error(name, too_big);

  std::FILE* f = std::fopen(name.c_str(), "rb");
  if (!f) return file_error(name, std::string("cannot open: ") + std::strerror(errno));
  // Read at most limit + 1 bytes, so pipes and special files are bounded too.
  std::string text;
  char buf[1 << 16];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) {
    text.append(buf, n);
    if (text.size() > kMaxKeyframesFileBytes) {
      std::fclose(f);
      return file_error(name, too_big);
    }
  }
  const bool read_failed = std::ferror(f) != 0;
  std::fclose(f);
  if (read_failed) return file_error(name, "cannot read the file");
  return parse_keyframes(text, name);
}

void save_keyframes(const std::filesystem::path& path, const anim::Clip& clip) {
  const std::string name = path.string();
  const std::string text = to_json(clip);
  const std::filesystem::path dir = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  // A hidden temporary next to the target: rename() is atomic only within one file system.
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
  while (done < text.size()) {
    const ssize_t w = ::write(fd, text.data() + done, text.size() - done);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) fail("cannot write");
    done += static_cast<std::size_t>(w);
  }
  // mkstemp makes 0600: keep the replaced file's mode, or make an ordinary 0644 document.
  struct stat st;
  ::fchmod(fd, ::stat(name.c_str(), &st) == 0 ? (st.st_mode & 07777) : 0644);
  if (::fsync(fd) != 0) fail("cannot flush to disk");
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

}  // namespace qs::io
