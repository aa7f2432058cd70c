#include "app/core/frame_times.h"

#include "app/core/frame_bench.h"

namespace qs::app {

void FrameTimes::add(double seconds, bool camera_moved) {
  std::vector<double>& v = camera_moved ? moving_ : still_;
  if (v.size() >= kMaxSamples) v.erase(v.begin(), v.begin() + std::ptrdiff_t(kMaxSamples / 2));
  v.push_back(1e3 * seconds);
}

WindowReport::FrameTimes FrameTimes::all() const {
  std::vector<double> v = still_;
  v.insert(v.end(), moving_.begin(), moving_.end());
  return summary(v);
}

WindowReport::FrameTimes FrameTimes::summary(const std::vector<double>& ms) {
  return {ms.size(), spread(ms).median};
}

}  // namespace qs::app
