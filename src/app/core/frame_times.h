// The window's frame intervals, split by whether the camera moved, for the --report medians. Memory is
// bounded: past kMaxSamples intervals of a kind, the older half of them is dropped (the median is then
// over the most recent ones).
#pragma once

#include <cstddef>
#include <vector>

#include "app/core/window_report.h"

namespace qs::app {

class FrameTimes {
 public:
  static constexpr std::size_t kMaxSamples = std::size_t{1} << 18;  // 2 MB of doubles per kind

  // One frame's interval (its start to the next frame's start), and whether its camera moved.
  void add(double seconds, bool camera_moved);
  WindowReport::FrameTimes all() const;
  WindowReport::FrameTimes still() const { return summary(still_); }
  WindowReport::FrameTimes moving() const { return summary(moving_); }

 private:
  static WindowReport::FrameTimes summary(const std::vector<double>& ms);
  std::vector<double> still_, moving_;  // milliseconds
};

}  // namespace qs::app
