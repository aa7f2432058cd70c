#include "app/core/window_state.h"

#include <algorithm>

namespace qs::app {

void toggle_pause(WindowState& s) {
  s.clock.set_paused(!s.clock.paused());
}

void change_speed(WindowState& s, double factor) {
  s.clock.set_speed(std::clamp(s.clock.speed() * factor, kMinSpeed, kMaxSpeed));
}

void step(WindowState& s, int direction) {
  if (!s.clock.paused()) return;
  s.clock.seek(double(s.clock.time()) + direction * kStepSeconds);
}

void restart(WindowState& s) {
  s.clock.restart();
}

void toggle_interactive(WindowState& s) {
  s.interactive = !s.interactive;
  s.status = s.interactive ? "interactive: trilinear filtering while the camera moves"
                           : "interactive off: anisotropic filtering always";
}

void follow_clip(WindowState& s, const anim::Clip& clip) {
  anim::PlaybackClock c(clip.start_time(), clip.end_time(), clip.loop());
  c.set_speed(s.clock.speed());
  c.set_paused(s.clock.paused());
  c.seek(s.clock.time());
  s.clock = c;
}

}  // namespace qs::app
