// Recorded image commands (synchronization2): layout transitions described by how the image is used
// before and after, image-to-image blits, and the mip chain of a texture. vkguide's named helpers
// (transition_image, copy_image_to_image, generate_mipmaps), with every stage and access spelled out,
// because lavapipe runs in order and only the validation layer sees a barrier that is too weak.
#pragma once

#include <cstdint>
#include <initializer_list>

#include "gpu/vk.h"

namespace qs::gpu {

// An image's layout and the stages/accesses of the commands that use it in that layout. As the
// "from" side of a transition only its writes matter (reads need no availability operation).
struct ImageUse {
  VkImageLayout layout = VK_IMAGE_LAYOUT_UNDEFINED;
  VkPipelineStageFlags2 stage = VK_PIPELINE_STAGE_2_NONE;
  VkAccessFlags2 access = VK_ACCESS_2_NONE;
};

namespace use {
// Rendered into (dynamic rendering's load/store and resolve included).
inline constexpr ImageUse kColorAttachment{
    VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
    VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT};
inline constexpr ImageUse kCopySource{VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_COPY_BIT,
                                      VK_ACCESS_2_TRANSFER_READ_BIT};
inline constexpr ImageUse kBlitSource{VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_BLIT_BIT,
                                      VK_ACCESS_2_TRANSFER_READ_BIT};
inline constexpr ImageUse kBlitTarget{VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_BLIT_BIT,
                                      VK_ACCESS_2_TRANSFER_WRITE_BIT};
// Written by a copy or a blit (a texture's levels: level 0 by the upload, the others by blits).
inline constexpr ImageUse kTransferTarget{VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                                          VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                                          VK_ACCESS_2_TRANSFER_WRITE_BIT};
// Copied into (vkCmdCopyImage).
inline constexpr ImageUse kCopyTarget{VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_COPY_BIT,
                                      VK_ACCESS_2_TRANSFER_WRITE_BIT};
// Depth-tested and written (loads, clears and stores happen in the fragment test stages too).
inline constexpr ImageUse kDepthAttachment{
    VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
    VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
    VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT};
// Sampled by fragment shaders. SHADER_READ (which covers SHADER_SAMPLED_READ) is the access the
// best-practices layer expects with SHADER_READ_ONLY_OPTIMAL (its ImageBarrierAccessLayout check).
inline constexpr ImageUse kSampled{VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                                   VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_READ_BIT};
}  // namespace use

// One image layout transition / dependency, every stage and access spelled out.
struct ImageBarrier {
  VkImage image = VK_NULL_HANDLE;
  VkPipelineStageFlags2 src_stage = VK_PIPELINE_STAGE_2_NONE;
  VkAccessFlags2 src_access = VK_ACCESS_2_NONE;
  VkPipelineStageFlags2 dst_stage = VK_PIPELINE_STAGE_2_NONE;
  VkAccessFlags2 dst_access = VK_ACCESS_2_NONE;
  VkImageLayout old_layout = VK_IMAGE_LAYOUT_UNDEFINED;
  VkImageLayout new_layout = VK_IMAGE_LAYOUT_UNDEFINED;
  VkImageAspectFlags aspect = VK_IMAGE_ASPECT_COLOR_BIT;
  std::uint32_t base_mip = 0;
  std::uint32_t mip_count = VK_REMAINING_MIP_LEVELS;
};

// Mip levels [base_mip, base_mip + mip_count) of a single-layer image.
struct MipRange {
  std::uint32_t base_mip = 0;
  std::uint32_t mip_count = VK_REMAINING_MIP_LEVELS;
};

// The barrier that makes `from`'s writes available to `to` and changes the layout.
ImageBarrier image_barrier(VkImage image, const ImageUse& from, const ImageUse& to,
                           VkImageAspectFlags aspect = VK_IMAGE_ASPECT_COLOR_BIT, MipRange mips = {});
// Several image barriers in one vkCmdPipelineBarrier2 (at most 8).
void barrier(VkCommandBuffer cmd, std::initializer_list<ImageBarrier> images);
void transition_image(VkCommandBuffer cmd, VkImage image, const ImageUse& from, const ImageUse& to,
                      MipRange mips = {});
// A global memory dependency (e.g. copy write -> host read before a readback buffer is mapped).
void memory_barrier(VkCommandBuffer cmd, VkPipelineStageFlags2 src_stage, VkAccessFlags2 src_access,
                    VkPipelineStageFlags2 dst_stage, VkAccessFlags2 dst_access);

// Blits level src_mip of `src` (TRANSFER_SRC_OPTIMAL) over the whole of level dst_mip of `dst`
// (TRANSFER_DST_OPTIMAL), scaling when the sizes differ; the two may be the same image.
void copy_image_to_image(VkCommandBuffer cmd, VkImage src, VkExtent2D src_size, VkImage dst,
                         VkExtent2D dst_size, VkFilter filter, std::uint32_t src_mip = 0,
                         std::uint32_t dst_mip = 0);
// Copies all of level 0 of `src` (TRANSFER_SRC_OPTIMAL) into `dst` (TRANSFER_DST_OPTIMAL): the same
// size, format and sample count (a multisampled image copies every sample), texel for texel.
void copy_whole_image(VkCommandBuffer cmd, VkImage src, VkImage dst, VkExtent2D size,
                      VkImageAspectFlags aspect = VK_IMAGE_ASPECT_COLOR_BIT);
// Fills levels 1..mip_levels-1 of a colour image by halving linear blits, each from the level above.
// In: every level TRANSFER_DST_OPTIMAL, level 0 written by a transfer. Out: every level sampled
// (SHADER_READ_ONLY_OPTIMAL, visible to fragment shaders).
void generate_mipmaps(VkCommandBuffer cmd, VkImage image, VkExtent2D size, std::uint32_t mip_levels);

}  // namespace qs::gpu
