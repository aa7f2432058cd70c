// Where a rendered frame goes. The renderer always draws into its own colour + depth images and records
// the same commands for every target; the target then adds its hand-off at the end of the frame's
// command buffer: the offscreen target copies the image into a per-frame readback buffer, the window
// target (window_target.h) blits it into the acquired swapchain image and presents. Chosen at run time.
#pragma once

#include <cstdint>
#include <vector>

#include "gpu/resources.h"

namespace qs::render {

class Target {
 public:
  virtual ~Target() = default;
  // Before recording frame `slot` (a window target acquires here). false: skip this frame.
  virtual bool begin(std::uint32_t /*slot*/) { return true; }
  // Records the hand-off. `color` is single-sampled, in COLOR_ATTACHMENT_OPTIMAL, last written by
  // COLOR_ATTACHMENT_OUTPUT. The target may leave it in any layout: the next frame starts from UNDEFINED.
  virtual void record_output(VkCommandBuffer cmd, std::uint32_t slot, const gpu::Image& color) = 0;
  // Semaphores for the frame's submission (a window target: wait on acquire, signal for present).
  virtual void semaphores(std::uint32_t /*slot*/, std::vector<VkSemaphoreSubmitInfo>& /*wait*/,
                          std::vector<VkSemaphoreSubmitInfo>& /*signal*/) {}
  // After the submission (a window target presents here).
  virtual void end(std::uint32_t /*slot*/) {}
  // The frame that last used `slot` has completed on the device (its fence signalled): results that
  // were copied for it can be read now. `tag` is what the caller passed with that frame.
  virtual void completed(std::uint32_t /*slot*/, std::uint64_t /*tag*/) {}
};

}  // namespace qs::render
