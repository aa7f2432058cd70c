// Headless target: no surface, no swapchain, no GLFW. With readback on, each frame's command buffer
// copies the colour image into that frame slot's own host-visible buffer, and the pixels are handed to
// a callback once the slot's fence has signalled, so reading frame N overlaps rendering N+1.
#pragma once

#include <array>
#include <cstdint>
#include <functional>

#include "render/config.h"
#include "render/target.h"

namespace qs::render {

class OffscreenTarget final : public Target {
 public:
  // Called from Renderer::render_frame/finish with the frame's tag and its tightly packed RGBA8 rows
  // (top to bottom). The pointer is valid only during the call.
  using Sink = std::function<void(std::uint64_t tag, const std::uint8_t* rgba, VkExtent2D extent)>;

  // sink == nullptr: nothing is copied (draw-only, for benchmarks).
  OffscreenTarget(const gpu::Context& ctx, VkExtent2D extent, Sink sink);
  ~OffscreenTarget() override;
  OffscreenTarget(const OffscreenTarget&) = delete;
  OffscreenTarget& operator=(const OffscreenTarget&) = delete;

  void record_output(VkCommandBuffer cmd, std::uint32_t slot, const gpu::Image& color) override;
  void completed(std::uint32_t slot, std::uint64_t tag) override;

 private:
  const gpu::Context& ctx_;
  VkExtent2D extent_;
  Sink sink_;
  std::array<gpu::Buffer, kFramesInFlight> readback_{};
};

}  // namespace qs::render
