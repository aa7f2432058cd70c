// Watches one file for changes by polling its stat (mtime, size, inode) at most every `interval`.
// Polling instead of inotify: it also sees the file being replaced by rename (how editors and
// io::save_keyframes write), a file that is deleted and comes back, and works on any filesystem; a
// stat every 100 ms costs nothing. A change is reported only once two checks in a row agree, so a
// file still being written in place (truncated, then filled) is not read half-way. Not thread-safe;
// call poll() from the main loop every frame.
#pragma once

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <functional>

namespace qs::app {

inline constexpr std::chrono::milliseconds kWatchInterval{100};

class FileWatcher {
 public:
  using Clock = std::chrono::steady_clock;
  // Where "now" comes from: the steady clock in the program, a synthetic one in tests.
  using TimeSource = std::function<Clock::time_point()>;

  explicit FileWatcher(std::filesystem::path path, std::chrono::milliseconds interval = kWatchInterval,
                       TimeSource now = Clock::now);

  // True once per change seen since the last true (or construction / rebaseline), at the first check
  // that finds the file as the check before it did (settled). Checks the file only when `interval`
  // has passed since the last check.
  bool poll() { return poll(now_()); }
  bool poll(Clock::time_point now);
  // Takes the file's current state as seen (after the program wrote the file itself).
  void rebaseline();
  const std::filesystem::path& path() const { return path_; }

  // What is compared. exists == false for a missing file (a change too, when it comes back).
  struct Stamp {
    bool exists = false;
    std::int64_t mtime_ns = 0;
    std::int64_t size = 0;
    std::uint64_t inode = 0;
    bool operator==(const Stamp&) const = default;
  };
  static Stamp stamp(const std::filesystem::path& path);

 private:
  std::filesystem::path path_;
  std::chrono::milliseconds interval_;
  TimeSource now_;
  Clock::time_point last_check_;
  Stamp last_;  // the state last reported (or taken as seen)
  Stamp seen_;  // the state at the previous check
};

}  // namespace qs::app
