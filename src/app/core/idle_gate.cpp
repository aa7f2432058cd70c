#include "app/core/idle_gate.h"

namespace qs::app {

bool IdleGate::should_draw(const IdleFacts& f) {
  settling_ = false;
  if (!enabled_) return true;
  const bool change = f.clock_running || f.camera_moving || f.input || f.ui_animating || f.content_changed ||
                      f.capture_pending || f.script_pending || f.quitting;
  if (change) {
    left_ = grace_;
    return true;
  }
  if (left_ > 0) {
    --left_;
    settling_ = true;
    return true;
  }
  ++skipped_;
  return false;
}

}  // namespace qs::app
