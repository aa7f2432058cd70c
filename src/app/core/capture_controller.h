// Which frames the window captures, and into which file: --screenshot (the scene) and
// --screenshot-with-overlay (the frame as shown) on the run's last frame, F12 / the overlay's button on
// the next frame. Only decisions: the window turns a CaptureRequest into a readback (window/screenshots.h).
#pragma once

#include <cstdint>
#include <ctime>
#include <functional>
#include <optional>
#include <string>

namespace qs::app {

struct CaptureRequest {
  std::string path;
  bool overlay = false;  // the frame as shown, overlay included
  bool user = false;     // F12 / the button: the status line says where it went
};

// "quatskull-YYYYMMDD-HHMMSS-N.png" for local time `t` and the session's N-th F12 screenshot.
std::string screenshot_name(std::time_t t, int n);

class CaptureController {
 public:
  // The file name of the next F12 screenshot (screenshot_name with the time now and a counter, unless a
  // test gives its own).
  using NameSource = std::function<std::string()>;

  // `frames`: --frames (0: no limit); `screenshot`, `with_overlay`: the options' files ("" when not given).
  CaptureController(long long frames, std::string screenshot, std::string with_overlay, NameSource name = {});

  // The run is over once this frame has been drawn: Esc / close / a signal (`quitting`), or --frames
  // frames presented.
  bool run_over(std::uint64_t presented, bool quitting) const {
    return quitting || (frames_ > 0 && presented >= std::uint64_t(frames_));
  }
  // Before drawing a frame, `presented` frames so far: the capture to take of it, at most one. The last
  // frame takes the final screenshot (--screenshot, else --screenshot-with-overlay), once; any other
  // frame an F12 request (`want_screenshot`, cleared when taken).
  std::optional<CaptureRequest> before_frame(std::uint64_t presented, bool quitting, bool& want_screenshot);
  // After the frame that ended the run: with both options given, the overlay screenshot, which takes one
  // more frame drawn just for it (one capture per frame).
  std::optional<CaptureRequest> after_last_frame() const;

 private:
  long long frames_;
  std::string screenshot_, with_overlay_;
  NameSource name_;
  bool final_requested_ = false;
};

}  // namespace qs::app
