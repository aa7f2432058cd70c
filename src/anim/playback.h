// Playback clocks: real-time (variable dt) and fixed-timestep (reproducible frames).
#pragma once

#include <cstdint>

namespace qs::anim {

// Wraps t into [start, end) when looping (keeping the overshoot: 8.1 in a 0..8 clip becomes 0.1),
// clamps to [start, end] otherwise. A zero-length clip always gives `start`.
//
// Difference from the original: QuatApp::Update resets mAnimTimePos to 0 once it passes the end and
// drops the overshoot, so its loop drifts by up to one frame per cycle and never shows t = end. We wrap
// by the clip length instead, so time = start + (elapsed mod length) exactly.
float wrap_time(double t, float start, float end, bool loop);

// Variable-timestep clock for the window: advance(dt) by real frame time × speed, pause, seek.
class PlaybackClock {
 public:
  PlaybackClock(float start, float end, bool loop) : start_(start), end_(end), loop_(loop), time_(start) {}
  void advance(double dt_seconds);
  void seek(double t) { time_ = wrap_time(t, start_, end_, loop_); }
  void restart() { time_ = start_; }
  void set_paused(bool p) { paused_ = p; }
  bool paused() const { return paused_; }
  void set_speed(double s) { speed_ = s; }
  double speed() const { return speed_; }
  float time() const { return static_cast<float>(time_); }

 private:
  float start_, end_;
  bool loop_;
  double time_;
  double speed_ = 1.0;
  bool paused_ = false;
};

// Fixed-timestep clock: time = start + frame × dt (computed in double from the frame number, so frame
// N's time never depends on how many frames came before), then wrapped like wrap_time.
float fixed_step_time(std::int64_t frame, double dt_seconds, float start, float end, bool loop);

}  // namespace qs::anim
