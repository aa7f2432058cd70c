// Whether the window draws this loop iteration or waits for events instead: a window with nothing
// changing (clock paused, camera still, no input, no reload, nothing pending) stops drawing, so a paused
// window costs almost no CPU. Pure logic over facts the loop already has, unit-tested without a window.
#pragma once

#include <cstdint>

namespace qs::app {

// Frames still drawn after the last change: ImGui settles hover and active states over the frames
// after an input event, and a reload's or edit's effects show up a frame late in the panels.
inline constexpr int kIdleGraceFrames = 3;

// What the loop knows this iteration; any true field is a change (or something only a frame can do).
struct IdleFacts {
  bool clock_running = false;    // not paused: the skull moves
  bool camera_moving = false;    // the last frame's camera moved, a movement key is held, or a move= step
  bool input = false;            // a key, mouse, scroll, focus, expose or resize event since the last check
  bool ui_animating = false;     // the overlay animates without input (a text field's blinking caret)
  bool content_changed = false;  // a reload attempt or Reload chosen, an edited clip, an MSAA change
  bool capture_pending = false;  // F12 / the overlay's button: the capture is taken of a drawn frame
  bool script_pending = false;   // --script-window steps left: their frames come only from drawing
  bool quitting = false;         // the last frame is drawn (and the final screenshot taken) once
};

class IdleGate {
 public:
  // `enabled` false (--no-idle, --quit-after): every iteration draws, as before idling existed.
  explicit IdleGate(bool enabled, int grace_frames = kIdleGraceFrames)
      : enabled_(enabled), grace_(grace_frames), left_(grace_frames) {}

  // True: draw this iteration. False: nothing changed for `grace_frames` drawn frames; the loop waits
  // for events (bounded) and counts the iteration as skipped. The first frames after start draw.
  bool should_draw(const IdleFacts& f);
  std::uint64_t skipped() const { return skipped_; }
  // The last should_draw drew a grace frame (nothing changed): unless something changes, the window
  // stops drawing within grace_frames, so the stats line says "idle" rather than a rate.
  bool settling() const { return settling_; }

 private:
  bool enabled_;
  int grace_;
  int left_;  // grace frames still to draw
  bool settling_ = false;
  std::uint64_t skipped_ = 0;
};

}  // namespace qs::app
