// Output checks by trying: a temporary file created and removed in the folder (see output_check.h).
#include "app/core/output_check.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <system_error>

namespace qs::app {

namespace fs = std::filesystem;

namespace {

std::string shown(const fs::path& folder) {
  return folder.empty() ? std::string(".") : folder.string();
}

// "" when a file can be created in the existing directory `folder`: the only test that holds for root
// (who may write into mode 0555 folders, but not into /sys or a read-only mount) is to try.
std::string writable_problem(const fs::path& folder) {
  std::string probe = (folder.empty() ? fs::path(".") : folder) / ".quatskull-write-test.XXXXXX";
  const int fd = ::mkostemp(probe.data(), O_CLOEXEC);
  if (fd < 0) return "the folder " + shown(folder) + " is not writable (" + std::strerror(errno) + ")";
  ::close(fd);
  ::unlink(probe.c_str());
  return "";
}

std::string missing_folder(const fs::path& folder) {
  return "the folder " + shown(folder) + " does not exist; create it first (mkdir -p " + shown(folder) +
         ") or give another path";
}

std::string not_a_folder(const fs::path& folder) {
  return "the folder " + shown(folder) + " does not exist (" + shown(folder) + " is not a folder)";
}

}  // namespace

std::string output_file_problem(const fs::path& file) {
  std::error_code ec;
  const fs::file_status st = fs::status(file, ec);
  if (fs::exists(st) && !fs::is_regular_file(st) && !fs::is_directory(st)) return "";  // FIFO, device
  fs::path target = file;  // a symlink's target is what is replaced, so its folder is the one written
  for (int links = 0; links < 40 && fs::is_symlink(fs::symlink_status(target, ec)); ++links) {
    const fs::path next = fs::read_symlink(target, ec);
    target = next.is_absolute() ? next : target.parent_path() / next;
  }
  const fs::path folder = target.parent_path();
  const fs::file_status fst = fs::status(folder.empty() ? fs::path(".") : folder, ec);
  if (!fs::exists(fst)) return missing_folder(folder);
  if (!fs::is_directory(fst)) return not_a_folder(folder);
  return writable_problem(folder);
}

std::string output_folder_problem(const fs::path& dir) {
  std::error_code ec;
  fs::path p = dir;
  // The nearest part of the path that exists is where create_directories would start.
  while (!p.empty() && !fs::exists(fs::symlink_status(p, ec))) p = p.parent_path();
  const fs::file_status st = fs::status(p.empty() ? fs::path(".") : p, ec);
  if (!fs::is_directory(st)) return not_a_folder(p);
  return writable_problem(p);
}

}  // namespace qs::app
