#include "render/offscreen_target.h"

#include "gpu/image_ops.h"

namespace qs::render {

OffscreenTarget::OffscreenTarget(const gpu::Context& ctx, VkExtent2D extent, Sink sink)
    : extent_(extent), sink_(std::move(sink)) {
  if (sink_) create_readback(ctx);
}

OffscreenTarget::OffscreenTarget(const gpu::Context& ctx, VkExtent2D extent) : extent_(extent) {
  create_readback(ctx);
}

void OffscreenTarget::create_readback(const gpu::Context& ctx) {
  const VkDeviceSize size = VkDeviceSize(extent_.width) * extent_.height * 4;
  // Host cached where available: the CPU reads every byte of it (uncached reads are slow on GPUs).
  for (gpu::Buffer& b : readback_)
    b = gpu::create_buffer(ctx, size, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                           VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT,
                           VK_MEMORY_PROPERTY_HOST_CACHED_BIT);
}

void OffscreenTarget::record_output(VkCommandBuffer cmd, std::uint32_t slot, const gpu::Image& color) {
  if (!readback_[slot].buffer) return;  // draw only
  // The buffers are sized for extent_: copying a larger image (a reconfigured renderer) would write past
  // them, a smaller one would read outside the image.
  if (color.extent.width != extent_.width || color.extent.height != extent_.height)
    throw gpu::Error("OffscreenTarget: the colour image's size differs from the readback buffers'");
  gpu::transition_image(cmd, color.image, gpu::use::kColorAttachment, gpu::use::kCopySource);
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
  if (sink_) sink_(tag, pixels(slot), extent_);
}

const std::uint8_t* OffscreenTarget::pixels(std::uint32_t slot) const {
  return static_cast<const std::uint8_t*>(readback_[slot].mapped);
}

}  // namespace qs::render
