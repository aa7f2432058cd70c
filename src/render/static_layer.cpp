#include "render/static_layer.h"

#include <cstring>

#include "render/config.h"

namespace qs::render {

// Bit-for-bit: a float that differs in any bit may change a pixel (so -0 and +0 count as different,
// which only costs a cache rebuild). GpuPass is vec4s and mat4s only, so it has no padding bytes
// (static_assert in gpu_types.h).
bool StaticKey::operator==(const StaticKey& o) const {
  // NOLINTNEXTLINE(bugprone-suspicious-memory-comparison): the bitwise comparison is the point
  return std::memcmp(&pass, &o.pass, sizeof pass) == 0 && trilinear == o.trilinear && cells == o.cells &&
         grid_area == o.grid_area;
}

StaticLayer::StaticLayer(const gpu::Context& ctx, VkExtent2D extent, VkSampleCountFlagBits samples,
                         VkFormat depth_format) {
  color_ =
      gpu::create_image(ctx, {.format = kColorFormat,
                              .extent = extent,
                              .usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                              .samples = samples});
  depth_ = gpu::create_image(
      ctx, {.format = depth_format,
            .extent = extent,
            .usage = VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
            .samples = samples,
            .aspect = VK_IMAGE_ASPECT_DEPTH_BIT});
}

FramePath StaticLayer::choose(const StaticKey& key) const {
  if (cached_ && *cached_ == key) return FramePath::kCached;
  if (last_ && !(*last_ == key)) return FramePath::kDirect;
  return FramePath::kRebuilt;
}

void StaticLayer::submitted(const StaticKey& key, FramePath path) {
  last_ = key;
  if (path == FramePath::kRebuilt) cached_ = key;
}

void StaticLayer::begin_draw(VkCommandBuffer cmd) const {
  // Frames still in flight may be copying from the saved images (reads: an execution dependency on
  // the copy stage is enough before they are overwritten).
  const gpu::ImageUse copied_from{VK_IMAGE_LAYOUT_UNDEFINED, VK_PIPELINE_STAGE_2_COPY_BIT};
  gpu::barrier(cmd, {gpu::image_barrier(color_.image, copied_from, gpu::use::kColorAttachment),
                     gpu::image_barrier(depth_.image, copied_from, gpu::use::kDepthAttachment,
                                        VK_IMAGE_ASPECT_DEPTH_BIT)});
}

void StaticLayer::end_draw(VkCommandBuffer cmd) const {
  gpu::barrier(cmd, {gpu::image_barrier(color_.image, gpu::use::kColorAttachment, gpu::use::kCopySource),
                     gpu::image_barrier(depth_.image, gpu::use::kDepthAttachment, gpu::use::kCopySource,
                                        VK_IMAGE_ASPECT_DEPTH_BIT)});
}

void StaticLayer::copy_into(VkCommandBuffer cmd, VkImage color, VkImage depth) const {
  gpu::barrier(
      cmd, {gpu::image_barrier(color, kFrameColorWrites, gpu::use::kCopyTarget),
            gpu::image_barrier(depth, kFrameDepthWrites, gpu::use::kCopyTarget, VK_IMAGE_ASPECT_DEPTH_BIT)});
  gpu::copy_whole_image(cmd, color_.image, color, color_.extent);
  gpu::copy_whole_image(cmd, depth_.image, depth, depth_.extent, VK_IMAGE_ASPECT_DEPTH_BIT);
  gpu::barrier(cmd, {gpu::image_barrier(color, gpu::use::kCopyTarget, gpu::use::kColorAttachment),
                     gpu::image_barrier(depth, gpu::use::kCopyTarget, gpu::use::kDepthAttachment,
                                        VK_IMAGE_ASPECT_DEPTH_BIT)});
}

}  // namespace qs::render
