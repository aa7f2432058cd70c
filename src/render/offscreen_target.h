// Headless target: no surface, no swapchain, no GLFW. With readback on, each frame's command buffer
// copies the colour image into that frame slot's own host-visible buffer, and the pixels can be read
// once the slot's fence has signalled (a callback, or pixels(slot)), so reading frame N overlaps
// rendering N+1.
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
  // Every frame is copied and no callback runs: the owner reads pixels(slot) after completed(slot).
  OffscreenTarget(const gpu::Context& ctx, VkExtent2D extent);

  void record_output(VkCommandBuffer cmd, std::uint32_t slot, const gpu::Image& color) override;
  void completed(std::uint32_t slot, std::uint64_t tag) override;

  // Slot `slot`'s tightly packed RGBA8 rows; valid from its completed() until the slot is recorded
  // again. nullptr for a draw-only target.
  const std::uint8_t* pixels(std::uint32_t slot) const;
  VkExtent2D extent() const { return extent_; }

 private:
  void create_readback(const gpu::Context& ctx);

  VkExtent2D extent_;
  Sink sink_;
  std::array<gpu::Buffer, kFramesInFlight> readback_{};
};

}  // namespace qs::render
