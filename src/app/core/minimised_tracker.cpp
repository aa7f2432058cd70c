#include "app/core/minimised_tracker.h"

namespace qs::app {

bool MinimisedTracker::update(bool minimised, WindowReport& report) {
  if (minimised == minimised_) return false;
  minimised_ = minimised;
  report.minimised = minimised;
  if (minimised) {
    if (log_) std::fprintf(log_, "window: minimised; waiting for events\n");
    waits_ = 0;
  } else {
    if (log_)
      std::fprintf(log_, "window: restored after %llu event waits\n",
                   static_cast<unsigned long long>(waits_));
    report.minimised_episodes.push_back(waits_);
  }
  return true;
}

void MinimisedTracker::count_wait(WindowReport& report) {
  ++waits_;
  ++report.minimised_waits;
}

void MinimisedTracker::finish(WindowReport& report) const {
  if (minimised_) report.minimised_episodes.push_back(waits_);
}

}  // namespace qs::app
