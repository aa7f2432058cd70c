#include "app/core/capture_controller.h"

#include <utility>

namespace qs::app {

std::string screenshot_name(std::time_t t, int n) {
  char buf[64];
  std::tm local{};
  localtime_r(&t, &local);
  std::strftime(buf, sizeof buf, "quatskull-%Y%m%d-%H%M%S", &local);
  return std::string(buf) + "-" + std::to_string(n) + ".png";
}

CaptureController::CaptureController(long long frames, std::string screenshot, std::string with_overlay,
                                     NameSource name)
    : frames_(frames),
      screenshot_(std::move(screenshot)),
      with_overlay_(std::move(with_overlay)),
      name_(std::move(name)) {
  if (!name_) name_ = [n = 0]() mutable { return screenshot_name(std::time(nullptr), ++n); };
}

std::optional<CaptureRequest> CaptureController::before_frame(std::uint64_t presented, bool quitting,
                                                              bool& want_screenshot) {
  const bool last_frame = run_over(presented + 1, quitting);
  const bool wants_final = !screenshot_.empty() || !with_overlay_.empty();
  if (last_frame && wants_final && !final_requested_) {
    final_requested_ = true;
    if (!screenshot_.empty()) return CaptureRequest{screenshot_, false, false};
    return CaptureRequest{with_overlay_, true, false};
  }
  if (!want_screenshot) return std::nullopt;
  want_screenshot = false;
  return CaptureRequest{name_(), false, true};
}

std::optional<CaptureRequest> CaptureController::after_last_frame() const {
  if (screenshot_.empty() || with_overlay_.empty()) return std::nullopt;
  return CaptureRequest{with_overlay_, true, false};
}

}  // namespace qs::app
