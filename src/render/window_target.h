// Window target: the renderer's frame goes to the acquired swapchain image by a blit (which also does
// the RGBA -> BGRA swizzle, UNORM to UNORM, so the bytes are the headless render's), then an optional
// overlay is recorded on top (the ImGui pass; it never touches the renderer's colour image), then the
// image is presented. Screenshots of the scene go through the headless capture path: an
// OffscreenTarget copies the colour image for the frames that ask for it, so F12/--screenshot PNGs
// are byte-for-byte what `quatskull render` would write at the same time and size.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <memory>

#include "gpu/swapchain.h"
#include "render/offscreen_target.h"

namespace qs::render {

class WindowTarget final : public Target {
 public:
  // Receives a captured frame's tightly packed RGBA8 rows (top to bottom); valid during the call.
  using Capture = std::function<void(const std::uint8_t* rgba, VkExtent2D extent)>;
  // Records the overlay into the swapchain image `image_index`, which is in COLOR_ATTACHMENT_OPTIMAL
  // with the scene already in it; it must leave the image in PRESENT_SRC_KHR.
  using Overlay = std::function<void(VkCommandBuffer cmd, std::uint32_t image_index)>;

  WindowTarget(const gpu::Context& ctx, gpu::Swapchain& swapchain);
  WindowTarget(const WindowTarget&) = delete;
  WindowTarget& operator=(const WindowTarget&) = delete;

  void set_overlay(Overlay overlay) { overlay_ = std::move(overlay); }
  // The next recorded frame is also copied out: the scene only (like headless), or with the overlay
  // (read back from the swapchain image). `done` runs once that frame has completed on the device.
  void capture_next(Capture done, bool with_overlay = false);
  // After the swapchain was recreated (device idle): resizes the capture buffers.
  void swapchain_changed();
  // Set when acquire or present reported OUT_OF_DATE / SUBOPTIMAL; cleared by swapchain_changed().
  bool needs_recreate() const { return needs_recreate_; }
  std::uint64_t presented() const { return presented_; }

  bool begin(std::uint32_t slot) override;
  void record_output(VkCommandBuffer cmd, std::uint32_t slot, const gpu::Image& color) override;
  void semaphores(std::uint32_t slot, std::vector<VkSemaphoreSubmitInfo>& wait,
                  std::vector<VkSemaphoreSubmitInfo>& signal) override;
  void end(std::uint32_t slot) override;
  void completed(std::uint32_t slot, std::uint64_t tag) override;

 private:
  struct SlotCapture {
    Capture done;
    bool overlay = false;
  };
  void create_buffers();
  // The capture asked for with capture_next, or none when it cannot be taken this frame (mid-resize).
  SlotCapture take_capture(std::uint32_t slot, const gpu::Image& color);
  // colour -> swapchain image (TRANSFER_DST_OPTIMAL); `copied`: colour is already a copy source.
  void blit_to_swapchain(VkCommandBuffer cmd, const gpu::Image& color, bool copied);
  // The overlay, or straight to PRESENT_SRC_KHR.
  void finish_swapchain_image(VkCommandBuffer cmd);
  void read_back_swapchain_image(VkCommandBuffer cmd, std::uint32_t slot);

  const gpu::Context& ctx_;
  gpu::Swapchain& swapchain_;
  Overlay overlay_;
  std::unique_ptr<OffscreenTarget> scene_capture_;  // the headless readback path, for scene captures
  std::array<gpu::Buffer, kFramesInFlight> overlay_readback_{};
  std::array<SlotCapture, kFramesInFlight> slot_capture_{};
  SlotCapture next_capture_;
  VkExtent2D capture_extent_{};
  bool needs_recreate_ = false;
  std::uint64_t presented_ = 0;
};

}  // namespace qs::render
