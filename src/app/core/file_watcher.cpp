#include "app/core/file_watcher.h"

#include <sys/stat.h>

#include <utility>

namespace qs::app {

FileWatcher::FileWatcher(std::filesystem::path path, std::chrono::milliseconds interval, TimeSource now)
    : path_(std::move(path)),
      interval_(interval),
      now_(std::move(now)),
      last_check_(now_()),
      last_(stamp(path_)),
      seen_(last_) {}

FileWatcher::Stamp FileWatcher::stamp(const std::filesystem::path& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return {};
  return {.exists = true,
          .mtime_ns = std::int64_t(st.st_mtim.tv_sec) * 1'000'000'000 + st.st_mtim.tv_nsec,
          .size = std::int64_t(st.st_size),
          .inode = std::uint64_t(st.st_ino)};
}

bool FileWatcher::poll(Clock::time_point now) {
  if (now - last_check_ < interval_) return false;
  last_check_ = now;
  const Stamp s = stamp(path_);
  const bool settled = s == seen_;
  seen_ = s;
  if (!settled || s == last_) return false;
  last_ = s;
  return true;
}

void FileWatcher::rebaseline() {
  last_ = seen_ = stamp(path_);
  last_check_ = now_();
}

}  // namespace qs::app
