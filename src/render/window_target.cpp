#include "render/window_target.h"

#include <utility>
#include <vector>

namespace qs::render {

WindowTarget::WindowTarget(const gpu::Context& ctx, gpu::Swapchain& swapchain)
    : ctx_(ctx), swapchain_(swapchain) {
  try {
    create_buffers();
  } catch (...) {
    destroy_buffers();  // the destructor does not run for a constructor that throws
    throw;
  }
}

WindowTarget::~WindowTarget() {
  destroy_buffers();
}

void WindowTarget::create_buffers() {
  capture_extent_ = swapchain_.extent();
  if (capture_extent_.width == 0 || capture_extent_.height == 0) return;
  scene_capture_ = std::make_unique<OffscreenTarget>(
      ctx_, capture_extent_, [this](std::uint64_t, const std::uint8_t* rgba, VkExtent2D e) {
        if (delivering_ && *delivering_) (*delivering_)(rgba, e);
      });
  const VkDeviceSize size = VkDeviceSize(capture_extent_.width) * capture_extent_.height * 4;
  for (gpu::Buffer& b : overlay_readback_)
    b = gpu::create_buffer(ctx_, size, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                           VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
}

void WindowTarget::destroy_buffers() {
  scene_capture_.reset();
  for (gpu::Buffer& b : overlay_readback_) gpu::destroy(ctx_.device(), b);
}

void WindowTarget::swapchain_changed() {
  destroy_buffers();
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

void WindowTarget::record_output(VkCommandBuffer cmd, std::uint32_t slot, const gpu::Image& color) {
  const VkImage dst = swapchain_.image();
  const VkExtent2D de = swapchain_.extent();
  SlotCapture cap = std::exchange(next_capture_, {});
  const bool same_size =
      color.extent.width == capture_extent_.width && color.extent.height == capture_extent_.height;
  if (cap.done && !cap.overlay && (!scene_capture_ || !same_size))
    cap = {};  // mid-resize: nothing to copy into
  if (cap.done && cap.overlay &&
      (!overlay_readback_[slot].buffer || de.width != capture_extent_.width ||
       de.height != capture_extent_.height))
    cap = {};

  if (cap.done && !cap.overlay) {
    // The headless path: colour -> TRANSFER_SRC, copy into this slot's readback buffer. The blit below
    // only has to wait for that layout transition (both are reads).
    scene_capture_->record_output(cmd, slot, color);
    gpu::barrier(cmd, {{.image = color.image,
                        .src_stage = VK_PIPELINE_STAGE_2_COPY_BIT,
                        .dst_stage = VK_PIPELINE_STAGE_2_BLIT_BIT,
                        .dst_access = VK_ACCESS_2_TRANSFER_READ_BIT,
                        .old_layout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                        .new_layout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL}});
  } else {
    gpu::barrier(cmd, {{.image = color.image,
                        .src_stage = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                        .src_access = VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                        .dst_stage = VK_PIPELINE_STAGE_2_BLIT_BIT,
                        .dst_access = VK_ACCESS_2_TRANSFER_READ_BIT,
                        .old_layout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                        .new_layout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL}});
  }
  // The swapchain image: its acquire semaphore is waited on at ALL_TRANSFER (see semaphores()), so
  // this transition starts from that stage; the old contents are discarded.
  gpu::barrier(cmd, {{.image = dst,
                      .src_stage = VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                      .dst_stage = VK_PIPELINE_STAGE_2_BLIT_BIT,
                      .dst_access = VK_ACCESS_2_TRANSFER_WRITE_BIT,
                      .old_layout = VK_IMAGE_LAYOUT_UNDEFINED,
                      .new_layout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL}});
  // Same size (the normal case): NEAREST copies every texel exactly, swizzling RGBA to the swapchain's
  // order. During a resize the sizes can differ for a frame; LINEAR scales then.
  const bool exact = color.extent.width == de.width && color.extent.height == de.height;
  const VkImageBlit2 region{
      .sType = VK_STRUCTURE_TYPE_IMAGE_BLIT_2,
      .srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1},
      .srcOffsets = {{0, 0, 0}, {int32_t(color.extent.width), int32_t(color.extent.height), 1}},
      .dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1},
      .dstOffsets = {{0, 0, 0}, {int32_t(de.width), int32_t(de.height), 1}}};
  const VkBlitImageInfo2 bi{.sType = VK_STRUCTURE_TYPE_BLIT_IMAGE_INFO_2,
                            .srcImage = color.image,
                            .srcImageLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                            .dstImage = dst,
                            .dstImageLayout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                            .regionCount = 1,
                            .pRegions = &region,
                            .filter = exact ? VK_FILTER_NEAREST : VK_FILTER_LINEAR};
  vkCmdBlitImage2(cmd, &bi);

  if (overlay_) {
    gpu::barrier(
        cmd, {{.image = dst,
               .src_stage = VK_PIPELINE_STAGE_2_BLIT_BIT,
               .src_access = VK_ACCESS_2_TRANSFER_WRITE_BIT,
               .dst_stage = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
               .dst_access = VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
               .old_layout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
               .new_layout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL}});
    overlay_(cmd,
             swapchain_.image_index());  // leaves PRESENT_SRC_KHR, writes done by COLOR_ATTACHMENT_OUTPUT
  } else {
    gpu::barrier(cmd, {{.image = dst,
                        .src_stage = VK_PIPELINE_STAGE_2_BLIT_BIT,
                        .src_access = VK_ACCESS_2_TRANSFER_WRITE_BIT,
                        .dst_stage = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                        .old_layout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                        .new_layout = VK_IMAGE_LAYOUT_PRESENT_SRC_KHR}});
  }

  if (cap.done && cap.overlay) {
    // What the user sees, overlay included: read the presented image back (hidden docs/test hook).
    gpu::barrier(cmd, {{.image = dst,
                        .src_stage = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                        .src_access = VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                        .dst_stage = VK_PIPELINE_STAGE_2_COPY_BIT,
                        .dst_access = VK_ACCESS_2_TRANSFER_READ_BIT,
                        .old_layout = VK_IMAGE_LAYOUT_PRESENT_SRC_KHR,
                        .new_layout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL}});
    const VkBufferImageCopy copy{.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1},
                                 .imageExtent = {de.width, de.height, 1}};
    vkCmdCopyImageToBuffer(cmd, dst, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, overlay_readback_[slot].buffer, 1,
                           &copy);
    gpu::barrier(cmd, {{.image = dst,
                        .src_stage = VK_PIPELINE_STAGE_2_COPY_BIT,
                        .dst_stage = VK_PIPELINE_STAGE_2_COPY_BIT,
                        .old_layout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                        .new_layout = VK_IMAGE_LAYOUT_PRESENT_SRC_KHR}});
    gpu::memory_barrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                        VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
  }
  slot_capture_[slot] = std::move(cap);
}

void WindowTarget::semaphores(std::uint32_t slot, std::vector<VkSemaphoreSubmitInfo>& wait,
                              std::vector<VkSemaphoreSubmitInfo>& signal) {
  wait.push_back({.sType = VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO,
                  .semaphore = swapchain_.acquire_semaphore(slot),
                  .stageMask = VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT});
  signal.push_back({.sType = VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO,
                    .semaphore = swapchain_.render_finished(),
                    .stageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT});
}

void WindowTarget::end(std::uint32_t) {
  const gpu::SwapResult r = swapchain_.present();
  if (r != gpu::SwapResult::kOk) needs_recreate_ = true;
  if (r != gpu::SwapResult::kRecreate) ++presented_;
}

void WindowTarget::completed(std::uint32_t slot, std::uint64_t tag) {
  SlotCapture cap = std::exchange(slot_capture_[slot], {});
  if (!cap.done) return;
  if (!cap.overlay) {
    delivering_ = &cap.done;
    scene_capture_->completed(slot, tag);
    delivering_ = nullptr;
    return;
  }
  // Swapchain order to RGBA, alpha forced opaque (as the headless capture does).
  const VkExtent2D e = capture_extent_;
  const auto* src = static_cast<const std::uint8_t*>(overlay_readback_[slot].mapped);
  std::vector<std::uint8_t> rgba(std::size_t(e.width) * e.height * 4);
  const bool bgra = swapchain_.format() == VK_FORMAT_B8G8R8A8_UNORM;
  for (std::size_t i = 0; i < rgba.size(); i += 4) {
    rgba[i + 0] = src[i + (bgra ? 2 : 0)];
    rgba[i + 1] = src[i + 1];
    rgba[i + 2] = src[i + (bgra ? 0 : 2)];
    rgba[i + 3] = 255;
  }
  cap.done(rgba.data(), e);
}

}  // namespace qs::render
