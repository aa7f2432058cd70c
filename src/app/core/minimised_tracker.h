// The window's minimised episodes as the run report counts them: entering and leaving (logged, and
// worth a report snapshot a test may wait for) and the blocking event waits of each episode.
#pragma once

#include <cstdint>
#include <cstdio>

#include "app/core/window_report.h"

namespace qs::app {

class MinimisedTracker {
 public:
  explicit MinimisedTracker(std::FILE* log = stderr) : log_(log) {}

  // Once per loop iteration with whether the window is minimised now: on entering, report.minimised
  // turns true; on leaving, it turns false and the episode's waits join report.minimised_episodes.
  // Returns true at either change.
  bool update(bool minimised, WindowReport& report);
  // One blocking event wait while minimised (this episode's and report.minimised_waits).
  void count_wait(WindowReport& report);
  // At exit: an episode still going on (quit while minimised) joins report.minimised_episodes.
  void finish(WindowReport& report) const;

 private:
  std::FILE* log_;
  bool minimised_ = false;
  std::uint64_t waits_ = 0;  // this episode's
};

}  // namespace qs::app
