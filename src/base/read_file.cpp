#include "base/read_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace qs::base {

std::string byte_size_text(std::uintmax_t bytes) {
  if (bytes >= (1u << 30) && bytes % (1u << 30) == 0) return std::to_string(bytes >> 30) + " GiB";
  if (bytes >= (1u << 20) && bytes % (1u << 20) == 0) return std::to_string(bytes >> 20) + " MiB";
  if (bytes >= (1u << 10) && bytes % (1u << 10) == 0) return std::to_string(bytes >> 10) + " KiB";
  return std::to_string(bytes) + " bytes";
}

std::optional<std::string> read_regular_file(const std::filesystem::path& path, std::uintmax_t max_bytes,
                                             std::string& error) {
  error.clear();
  // O_NONBLOCK: opening a FIFO with no writer returns at once instead of waiting for one; the type
  // check below then refuses it. On a regular file the flag changes nothing.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
  if (fd < 0) {
    error = std::string("cannot read: ") + std::strerror(errno);
    return std::nullopt;
  }
  struct stat st;
  std::optional<std::string> out;
  if (::fstat(fd, &st) != 0) {
    error = std::string("cannot read: ") + std::strerror(errno);
  } else if (S_ISDIR(st.st_mode)) {
    error = "is a directory, not a file";
  } else if (!S_ISREG(st.st_mode)) {
    error = "is not a regular file";
  } else if (std::uintmax_t(st.st_size) > max_bytes) {
    error = "is larger than the " + byte_size_text(max_bytes) + " limit";
  } else {
    std::string bytes(std::size_t(st.st_size), '\0');
    std::size_t done = 0;
    while (done < bytes.size()) {
      const ssize_t n = ::read(fd, bytes.data() + done, bytes.size() - done);
      if (n < 0 && errno == EINTR) continue;
      if (n < 0) {
        error = std::string("cannot read: ") + std::strerror(errno);
        break;
      }
      if (n == 0) break;  // the file shrank while we read it: what is there is the file
      done += std::size_t(n);
    }
    if (error.empty()) {
      bytes.resize(done);
      out = std::move(bytes);
    }
  }
  ::close(fd);
  return out;
}

}  // namespace qs::base
