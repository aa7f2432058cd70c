#include "render/window_target.h"

#include <utility>
#include <vector>

#include "gpu/image_ops.h"

namespace qs::render {

WindowTarget::WindowTarget(const gpu::Context& ctx, gpu::Swapchain& swapchain)
    : ctx_(ctx), swapchain_(swapchain) {
  create_buffers();
}

void WindowTarget::create_buffers() {
  scene_capture_.reset();
  overlay_readback_ = {};
  capture_extent_ = swapchain_.extent();
  if (capture_extent_.width == 0 || capture_extent_.height == 0) return;
  scene_capture_ = std::make_unique<OffscreenTarget>(ctx_, capture_extent_);
  const VkDeviceSize size = VkDeviceSize(capture_extent_.width) * capture_extent_.height * 4;
  for (gpu::Buffer& b : overlay_readback_)
    b = gpu::create_buffer(ctx_, size, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                           VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
}

void WindowTarget::swapchain_changed() {
  create_buffers();
  needs_recreate_ = false;
}

void WindowTarget::capture_next(Capture done, bool with_overlay) {
  next_capture_ = {std::move(done), with_overlay};
}

bool WindowTarget::begin(std::uint32_t slot) {
  if (!swapchain_.valid() || needs_recreate_) return false;
  switch (swapchain_.acquire(slot)) {
    case gpu::SwapResult::kRecreate:
      needs_recreate_ = true;
      return false;
    case gpu::SwapResult::kSuboptimal:
      needs_recreate_ = true;
      return true;  // still draw and present this one
    case gpu::SwapResult::kOk:
      return true;
  }
  return true;
}

WindowTarget::SlotCapture WindowTarget::take_capture(std::uint32_t slot, const gpu::Image& color) {
  SlotCapture cap = std::exchange(next_capture_, {});
  if (!cap.done) return {};
  const VkExtent2D de = swapchain_.extent();
  const VkExtent2D size = cap.overlay ? de : color.extent;
  const bool buffers =
      cap.overlay ? overlay_readback_[slot].buffer != VK_NULL_HANDLE : scene_capture_ != nullptr;
  if (!buffers || size.width != capture_extent_.width || size.height != capture_extent_.height)
    return {};  // mid-resize: nothing to copy into
  return cap;
}

void WindowTarget::record_output(VkCommandBuffer cmd, std::uint32_t slot, const gpu::Image& color) {
  SlotCapture cap = take_capture(slot, color);
  // The headless path: colour -> TRANSFER_SRC, copied into this slot's readback buffer.
  if (cap.done && !cap.overlay) scene_capture_->record_output(cmd, slot, color);
  blit_to_swapchain(cmd, color, cap.done && !cap.overlay);
  finish_swapchain_image(cmd);
  if (cap.done && cap.overlay) read_back_swapchain_image(cmd, slot);
  slot_capture_[slot] = std::move(cap);
}

void WindowTarget::blit_to_swapchain(VkCommandBuffer cmd, const gpu::Image& color, bool copied) {
  const VkImage dst = swapchain_.image();
  const VkExtent2D de = swapchain_.extent();
  // After a copy the blit only has to wait for that layout transition (both are reads).
  gpu::transition_image(cmd, color.image, copied ? gpu::use::kCopySource : gpu::use::kColorAttachment,
                        gpu::use::kBlitSource);
  // The swapchain image: its acquire semaphore is waited on at ALL_TRANSFER (see semaphores()), so
  // this transition starts from that stage; the old contents are discarded.
  gpu::transition_image(cmd, dst, {VK_IMAGE_LAYOUT_UNDEFINED, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT},
                        gpu::use::kBlitTarget);
  // Same size (the normal case): NEAREST copies every texel exactly, swizzling RGBA to the swapchain's
  // order. During a resize the sizes can differ for a frame; LINEAR scales then.
  const bool exact = color.extent.width == de.width && color.extent.height == de.height;
  gpu::copy_image_to_image(cmd, color.image, color.extent, dst, de,
                           exact ? VK_FILTER_NEAREST : VK_FILTER_LINEAR);
}

void WindowTarget::finish_swapchain_image(VkCommandBuffer cmd) {
  const VkImage dst = swapchain_.image();
  if (overlay_) {
    gpu::transition_image(cmd, dst, gpu::use::kBlitTarget, gpu::use::kColorAttachment);
    // Leaves PRESENT_SRC_KHR, its writes done by COLOR_ATTACHMENT_OUTPUT.
    overlay_(cmd, swapchain_.image_index());
  } else {
    gpu::transition_image(cmd, dst, gpu::use::kBlitTarget,
                          {VK_IMAGE_LAYOUT_PRESENT_SRC_KHR, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT});
  }
}

void WindowTarget::read_back_swapchain_image(VkCommandBuffer cmd, std::uint32_t slot) {
  // What the user sees, overlay included: read the presented image back (hidden docs/test hook).
  const VkImage dst = swapchain_.image();
  const VkExtent2D de = swapchain_.extent();
  const gpu::ImageUse presented{VK_IMAGE_LAYOUT_PRESENT_SRC_KHR,
                                VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                                VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT};
  gpu::transition_image(cmd, dst, presented, gpu::use::kCopySource);
  const VkBufferImageCopy copy{.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1},
                               .imageExtent = {de.width, de.height, 1}};
  vkCmdCopyImageToBuffer(cmd, dst, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, overlay_readback_[slot].buffer, 1,
                         &copy);
  gpu::transition_image(cmd, dst, gpu::use::kCopySource,
                        {VK_IMAGE_LAYOUT_PRESENT_SRC_KHR, VK_PIPELINE_STAGE_2_COPY_BIT});
  gpu::memory_barrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                      VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
}

void WindowTarget::semaphores(std::uint32_t slot, std::vector<VkSemaphoreSubmitInfo>& wait,
                              std::vector<VkSemaphoreSubmitInfo>& signal) {
  wait.push_back({.sType = VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO,
                  .semaphore = swapchain_.acquire_semaphore(slot),
                  .stageMask = VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT});
  // Presentation waits for the last writes to the swapchain image (blit or overlay draw) and for its
  // transition to PRESENT_SRC, whose barriers end in colour output or the readback copy.
  signal.push_back(
      {.sType = VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO,
       .semaphore = swapchain_.render_finished(),
       .stageMask = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT});
}

void WindowTarget::end(std::uint32_t) {
  const gpu::SwapResult r = swapchain_.present();
  if (r != gpu::SwapResult::kOk) needs_recreate_ = true;
  if (r != gpu::SwapResult::kRecreate) ++presented_;
}

void WindowTarget::completed(std::uint32_t slot, std::uint64_t) {
  SlotCapture cap = std::exchange(slot_capture_[slot], {});
  if (!cap.done) return;
  const VkExtent2D e = capture_extent_;
  if (!cap.overlay) {
    cap.done(scene_capture_->pixels(slot), e);
    return;
  }
  // Swapchain order to RGBA. Alpha is the scene's 1.0: ImGui blends alpha as src + dst * (1 - src).
  const auto* src = static_cast<const std::uint8_t*>(overlay_readback_[slot].mapped);
  std::vector<std::uint8_t> rgba(src, src + std::size_t(e.width) * e.height * 4);
  if (swapchain_.format() == VK_FORMAT_B8G8R8A8_UNORM)
    for (std::size_t i = 0; i < rgba.size(); i += 4) std::swap(rgba[i], rgba[i + 2]);
  cap.done(rgba.data(), e);
}

}  // namespace qs::render
