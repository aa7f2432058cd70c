#include "render/offscreen_target.h"

namespace qs::render {

OffscreenTarget::OffscreenTarget(const gpu::Context& ctx, VkExtent2D extent, Sink sink)
    : ctx_(ctx), extent_(extent), sink_(std::move(sink)) {
  if (!sink_) return;
  const VkDeviceSize size = VkDeviceSize(extent.width) * extent.height * 4;
  try {
    // Host cached where available: the CPU reads every byte of it (uncached reads are slow on GPUs).
    const VkMemoryPropertyFlags host =
        VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
    for (gpu::Buffer& b : readback_) {
      try {
        b = gpu::create_buffer(ctx, size, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                               host | VK_MEMORY_PROPERTY_HOST_CACHED_BIT);
      } catch (const gpu::Error&) {
        b = gpu::create_buffer(ctx, size, VK_BUFFER_USAGE_TRANSFER_DST_BIT, host);
      }
    }
  } catch (...) {
    for (gpu::Buffer& b : readback_) gpu::destroy(ctx.device(), b);
    throw;
  }
}

OffscreenTarget::~OffscreenTarget() {
  for (gpu::Buffer& b : readback_) gpu::destroy(ctx_.device(), b);
}

void OffscreenTarget::record_output(VkCommandBuffer cmd, std::uint32_t slot, const gpu::Image& color) {
  if (!sink_) return;
  // The buffers are sized for extent_: copying a larger image (a reconfigured renderer) would write past
  // them, a smaller one would read outside the image.
  if (color.extent.width != extent_.width || color.extent.height != extent_.height)
    throw gpu::Error("OffscreenTarget: the colour image's size differs from the readback buffers'");
  gpu::barrier(cmd, {{.image = color.image,
                      .src_stage = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                      .src_access = VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                      .dst_stage = VK_PIPELINE_STAGE_2_COPY_BIT,
                      .dst_access = VK_ACCESS_2_TRANSFER_READ_BIT,
                      .old_layout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                      .new_layout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL}});
  const VkBufferImageCopy region{.bufferOffset = 0,
                                 .bufferRowLength = 0,  // tightly packed
                                 .bufferImageHeight = 0,
                                 .imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1},
                                 .imageOffset = {0, 0, 0},
                                 .imageExtent = {extent_.width, extent_.height, 1}};
  vkCmdCopyImageToBuffer(cmd, color.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, readback_[slot].buffer, 1,
                         &region);
  // Make the copy visible to host reads after the fence wait.
  gpu::memory_barrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                      VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
}

void OffscreenTarget::completed(std::uint32_t slot, std::uint64_t tag) {
  if (sink_) sink_(tag, static_cast<const std::uint8_t*>(readback_[slot].mapped), extent_);
}

}  // namespace qs::render
