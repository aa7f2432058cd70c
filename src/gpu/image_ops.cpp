#include "gpu/image_ops.h"

#include <algorithm>

namespace qs::gpu {

namespace {
// Only writes need to be made available; a read in a source access mask would be noise.
constexpr VkAccessFlags2 kWrites = VK_ACCESS_2_SHADER_WRITE_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT |
                                   VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT |
                                   VK_ACCESS_2_TRANSFER_WRITE_BIT | VK_ACCESS_2_HOST_WRITE_BIT |
                                   VK_ACCESS_2_MEMORY_WRITE_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT;

std::int32_t side(std::uint32_t v) {
  return static_cast<std::int32_t>(v);
}
}  // namespace

ImageBarrier image_barrier(VkImage image, const ImageUse& from, const ImageUse& to, VkImageAspectFlags aspect,
                           MipRange mips) {
  return {.image = image,
          .src_stage = from.stage,
          .src_access = from.access & kWrites,
          .dst_stage = to.stage,
          .dst_access = to.access,
          .old_layout = from.layout,
          .new_layout = to.layout,
          .aspect = aspect,
          .base_mip = mips.base_mip,
          .mip_count = mips.mip_count};
}

void barrier(VkCommandBuffer cmd, std::initializer_list<ImageBarrier> images) {
  VkImageMemoryBarrier2 b[8];
  std::uint32_t n = 0;
  for (const ImageBarrier& i : images) {
    if (n == 8) throw Error("barrier: more than 8 image barriers in one call");
    b[n++] = VkImageMemoryBarrier2{.sType = VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2,
                                   .srcStageMask = i.src_stage,
                                   .srcAccessMask = i.src_access,
                                   .dstStageMask = i.dst_stage,
                                   .dstAccessMask = i.dst_access,
                                   .oldLayout = i.old_layout,
                                   .newLayout = i.new_layout,
                                   .srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED,
                                   .dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED,
                                   .image = i.image,
                                   .subresourceRange = {i.aspect, i.base_mip, i.mip_count, 0, 1}};
  }
  VkDependencyInfo di{
      .sType = VK_STRUCTURE_TYPE_DEPENDENCY_INFO, .imageMemoryBarrierCount = n, .pImageMemoryBarriers = b};
  vkCmdPipelineBarrier2(cmd, &di);
}

void transition_image(VkCommandBuffer cmd, VkImage image, const ImageUse& from, const ImageUse& to,
                      MipRange mips) {
  barrier(cmd, {image_barrier(image, from, to, VK_IMAGE_ASPECT_COLOR_BIT, mips)});
}

void memory_barrier(VkCommandBuffer cmd, VkPipelineStageFlags2 src_stage, VkAccessFlags2 src_access,
                    VkPipelineStageFlags2 dst_stage, VkAccessFlags2 dst_access) {
  VkMemoryBarrier2 m{.sType = VK_STRUCTURE_TYPE_MEMORY_BARRIER_2,
                     .srcStageMask = src_stage,
                     .srcAccessMask = src_access,
                     .dstStageMask = dst_stage,
                     .dstAccessMask = dst_access};
  VkDependencyInfo di{
      .sType = VK_STRUCTURE_TYPE_DEPENDENCY_INFO, .memoryBarrierCount = 1, .pMemoryBarriers = &m};
  vkCmdPipelineBarrier2(cmd, &di);
}

void copy_image_to_image(VkCommandBuffer cmd, VkImage src, VkExtent2D src_size, VkImage dst,
                         VkExtent2D dst_size, VkFilter filter, std::uint32_t src_mip, std::uint32_t dst_mip) {
  const VkImageBlit2 region{.sType = VK_STRUCTURE_TYPE_IMAGE_BLIT_2,
                            .srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, src_mip, 0, 1},
                            .srcOffsets = {{0, 0, 0}, {side(src_size.width), side(src_size.height), 1}},
                            .dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, dst_mip, 0, 1},
                            .dstOffsets = {{0, 0, 0}, {side(dst_size.width), side(dst_size.height), 1}}};
  const VkBlitImageInfo2 bi{.sType = VK_STRUCTURE_TYPE_BLIT_IMAGE_INFO_2,
                            .srcImage = src,
                            .srcImageLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                            .dstImage = dst,
                            .dstImageLayout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                            .regionCount = 1,
                            .pRegions = &region,
                            .filter = filter};
  vkCmdBlitImage2(cmd, &bi);
}

void copy_whole_image(VkCommandBuffer cmd, VkImage src, VkImage dst, VkExtent2D size,
                      VkImageAspectFlags aspect) {
  const VkImageCopy2 region{.sType = VK_STRUCTURE_TYPE_IMAGE_COPY_2,
                            .srcSubresource = {aspect, 0, 0, 1},
                            .dstSubresource = {aspect, 0, 0, 1},
                            .extent = {size.width, size.height, 1}};
  const VkCopyImageInfo2 ci{.sType = VK_STRUCTURE_TYPE_COPY_IMAGE_INFO_2,
                            .srcImage = src,
                            .srcImageLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                            .dstImage = dst,
                            .dstImageLayout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                            .regionCount = 1,
                            .pRegions = &region};
  vkCmdCopyImage2(cmd, &ci);
}

void generate_mipmaps(VkCommandBuffer cmd, VkImage image, VkExtent2D size, std::uint32_t mip_levels) {
  // Level i is blitted from level i-1, which first becomes a blit source.
  for (std::uint32_t i = 1; i < mip_levels; ++i) {
    transition_image(cmd, image, use::kTransferTarget, use::kBlitSource, {i - 1, 1});
    const VkExtent2D half{std::max(size.width / 2, 1u), std::max(size.height / 2, 1u)};
    copy_image_to_image(cmd, image, size, image, half, VK_FILTER_LINEAR, i - 1, i);
    size = half;
  }
  // Levels 0..mip_levels-2 are blit sources now, the last one a transfer target; all become sampled.
  if (mip_levels > 1) transition_image(cmd, image, use::kBlitSource, use::kSampled, {0, mip_levels - 1});
  transition_image(cmd, image, use::kTransferTarget, use::kSampled, {mip_levels - 1, 1});
}

}  // namespace qs::gpu
