// The clip a front end plays, owned together with the cursor sampler that plays it.
#pragma once

#include <utility>

#include <glm/mat4x4.hpp>

#include "anim/clip.h"

namespace qs::app {

// anim::Sampler keeps a pointer to its clip, so the two live and change together here: the clip can only
// be replaced through replace(), which rebuilds the sampler on the new clip, and a ClipPlayer can be
// neither copied nor moved (a copy's sampler would still point into the original's clip).
class ClipPlayer {
 public:
  explicit ClipPlayer(anim::Clip clip = {}) : clip_(std::move(clip)), sampler_(clip_) {}
  ClipPlayer(const ClipPlayer&) = delete;
  ClipPlayer& operator=(const ClipPlayer&) = delete;

  // The new clip plays from the next world() on; the old one is gone.
  void replace(anim::Clip clip) {
    clip_ = std::move(clip);
    sampler_ = anim::Sampler(clip_);
  }
  const anim::Clip& clip() const { return clip_; }

  // The skull's world matrix at clip time t (clamped to the clip like Clip::sample): the call the window
  // makes once per frame. Amortized O(1) while t moves forward (see anim::Sampler).
  glm::mat4 world(float t) { return sampler_.sample_world(t); }
  // The pose world(t) is the matrix of, from the same sampler: what the overlay shows of the frame.
  anim::Pose pose(float t) { return sampler_.sample(t); }

 private:
  anim::Clip clip_;        // declared before sampler_: constructed first, destroyed last
  anim::Sampler sampler_;  // always points at clip_
};

}  // namespace qs::app
