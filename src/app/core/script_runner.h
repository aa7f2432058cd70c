// Plays the --script-window test hook (window_script.h) against the window: each step once its frame has
// been presented, in the order given; an iconify= step holds the window minimised for its milliseconds
// (whether or not the X server unmapped it), and a move= step walks the camera forward for its frames.
// Pure logic over a ScriptTarget, so the order and the timing are unit-tested without a window.
#pragma once

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "app/core/key.h"
#include "app/core/window_script.h"

namespace qs::app {

// What the steps act on: the window and its state in the program (window/script_target.h), a recorder in
// the tests.
class ScriptTarget {
 public:
  virtual ~ScriptTarget() = default;
  virtual void resize(int width, int height) = 0;
  virtual void iconify() = 0;
  virtual void restore() = 0;
  virtual void press(Key k) = 0;  // handled exactly like a real key press
  // The editor's steps (window_script.h): focus=, edit=, answer=, close.
  virtual void focus(const FieldRequest& f) = 0;
  virtual void edit(const FieldRequest& f) = 0;
  virtual void answer(PromptAnswer a) = 0;
  virtual void close() = 0;
};

class ScriptRunner {
 public:
  using Clock = std::chrono::steady_clock;

  // `log` gets one "window: script: ..." line per step acted on (nullptr: none).
  explicit ScriptRunner(std::vector<ScriptStep> steps, std::FILE* log = stderr);

  // Once per loop iteration: runs, in order, every step not yet run whose frame is <= `presented`.
  void run_due(std::uint64_t presented, Clock::time_point now, ScriptTarget& target);
  // An iconify= step's time has not run out yet (and no restore step came since).
  bool holds_minimised() const { return minimised_until_.has_value(); }
  // How long the loop may block waiting for events while the window is minimised: `max_wait`, or less so
  // that it wakes when an iconify= hold runs out; 0 when the hold ran out by `now`, which ends it and
  // restores the window (target.restore()).
  double minimised_wait(Clock::time_point now, double max_wait, ScriptTarget& target);
  // A move= step walks the camera forward in the frame drawn after `presented` frames.
  bool moving(std::uint64_t presented) const { return presented < move_until_; }
  bool finished() const { return next_ == steps_.size(); }
  // The bundled clip a clip= step asked for since the last call (the window opens it), if any.
  std::optional<std::string> take_clip();

 private:
  void run(const ScriptStep& s, std::uint64_t presented, Clock::time_point now, ScriptTarget& target);
  void run_editor_step(const ScriptStep& s, ScriptTarget& target);

  std::vector<ScriptStep> steps_;
  std::FILE* log_;
  std::size_t next_ = 0;                              // the first step not yet run
  std::optional<Clock::time_point> minimised_until_;  // iconify=MS: minimised until then
  std::optional<std::string> clip_;                   // clip=NAME, until taken
  std::uint64_t move_until_ = 0;                      // move=N: forward until this many frames were presented
};

}  // namespace qs::app
