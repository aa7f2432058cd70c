#include "app/core/window_state.h"

#include <algorithm>

namespace qs::app {

void toggle_pause(DemoState& s) {
  s.clock.set_paused(!s.clock.paused());
}

void change_speed(DemoState& s, double factor) {
  s.clock.set_speed(std::clamp(s.clock.speed() * factor, kMinSpeed, kMaxSpeed));
}

void step(DemoState& s, int direction) {
  if (!s.clock.paused()) return;
  s.clock.seek(double(s.clock.time()) + direction * kStepSeconds);
}

void restart(DemoState& s) {
  s.clock.restart();
}

}  // namespace qs::app
