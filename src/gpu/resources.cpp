#include "gpu/resources.h"

#include <algorithm>
#include <cstring>

#include "gpu/image_ops.h"

namespace qs::gpu {

namespace {
// Memory from the context's allocator for `buffer` / `image`, bound at the sub-range's offset.
Allocation bind_new_memory(const Context& ctx, VkBuffer buffer, VkMemoryPropertyFlags props,
                           VkMemoryPropertyFlags preferred, Lifetime lifetime) {
  VkMemoryRequirements req{};
  vkGetBufferMemoryRequirements(ctx.device(), buffer, &req);
  Allocation mem = ctx.allocator().allocate(
      {.requirements = req, .required = props, .preferred = preferred, .lifetime = lifetime});
  VK_CHECK(vkBindBufferMemory(ctx.device(), buffer, mem.memory(), mem.offset()));
  return mem;
}

Allocation bind_new_memory(const Context& ctx, VkImage image, Lifetime lifetime) {
  VkMemoryRequirements req{};
  vkGetImageMemoryRequirements(ctx.device(), image, &req);
  Allocation mem = ctx.allocator().allocate({.requirements = req,
                                             .required = VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT,
                                             .lifetime = lifetime,
                                             .kind = ResourceKind::kOptimal});
  VK_CHECK(vkBindImageMemory(ctx.device(), image, mem.memory(), mem.offset()));
  return mem;
}

// The stages and accesses that read a buffer of `usage` after its upload.
void reads_of(VkBufferUsageFlags usage, VkPipelineStageFlags2& stage, VkAccessFlags2& access) {
  stage = VK_PIPELINE_STAGE_2_NONE;
  access = VK_ACCESS_2_NONE;
  if (usage & VK_BUFFER_USAGE_VERTEX_BUFFER_BIT) {
    stage |= VK_PIPELINE_STAGE_2_VERTEX_ATTRIBUTE_INPUT_BIT;
    access |= VK_ACCESS_2_VERTEX_ATTRIBUTE_READ_BIT;
  }
  if (usage & VK_BUFFER_USAGE_INDEX_BUFFER_BIT) {
    stage |= VK_PIPELINE_STAGE_2_INDEX_INPUT_BIT;
    access |= VK_ACCESS_2_INDEX_READ_BIT;
  }
  const VkPipelineStageFlags2 shaders =
      VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT | VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT;
  if (usage & VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT) {
    stage |= shaders;
    access |= VK_ACCESS_2_UNIFORM_READ_BIT;
  }
  if (usage & VK_BUFFER_USAGE_STORAGE_BUFFER_BIT) {
    stage |= shaders;
    access |= VK_ACCESS_2_SHADER_STORAGE_READ_BIT;
  }
}
}  // namespace

Buffer create_buffer(const Context& ctx, VkDeviceSize size, VkBufferUsageFlags usage,
                     VkMemoryPropertyFlags props, VkMemoryPropertyFlags preferred, Lifetime lifetime) {
  const VkDevice dev = ctx.device();
  Buffer b;
  b.size = size;
  const VkBufferCreateInfo ci{.sType = VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO,
                              .size = size,
                              .usage = usage,
                              .sharingMode = VK_SHARING_MODE_EXCLUSIVE};
  VkBuffer buffer = VK_NULL_HANDLE;
  VK_CHECK(vkCreateBuffer(dev, &ci, nullptr, &buffer));
  b.buffer = {dev, buffer};
  b.memory = bind_new_memory(ctx, buffer, props, preferred, lifetime);
  b.mapped = b.memory.mapped();  // the block stays mapped while the allocator holds it
  return b;
}

Image create_image(const Context& ctx, const ImageDesc& d) {
  const VkDevice dev = ctx.device();
  Image img;
  img.format = d.format;
  img.extent = d.extent;
  img.mip_levels = d.mip_levels;
  img.samples = d.samples;
  img.aspect = d.aspect;
  const VkImageCreateInfo ci{.sType = VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO,
                             .imageType = VK_IMAGE_TYPE_2D,
                             .format = d.format,
                             .extent = {d.extent.width, d.extent.height, 1},
                             .mipLevels = d.mip_levels,
                             .arrayLayers = 1,
                             .samples = d.samples,
                             .tiling = VK_IMAGE_TILING_OPTIMAL,
                             .usage = d.usage,
                             .sharingMode = VK_SHARING_MODE_EXCLUSIVE,
                             .initialLayout = VK_IMAGE_LAYOUT_UNDEFINED};
  VkImage image = VK_NULL_HANDLE;
  VK_CHECK(vkCreateImage(dev, &ci, nullptr, &image));
  img.image = {dev, image};
  img.memory = bind_new_memory(ctx, image, d.lifetime);
  const VkImageViewCreateInfo vi{.sType = VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO,
                                 .image = image,
                                 .viewType = VK_IMAGE_VIEW_TYPE_2D,
                                 .format = d.format,
                                 .subresourceRange = {d.aspect, 0, d.mip_levels, 0, 1}};
  VkImageView view = VK_NULL_HANDLE;
  VK_CHECK(vkCreateImageView(dev, &vi, nullptr, &view));
  img.view = {dev, view};
  return img;
}

void submit_now(const Context& ctx, const std::function<void(VkCommandBuffer)>& record) {
  const VkDevice dev = ctx.device();
  const UniqueCommandPool pool =
      create_command_pool(dev, ctx.queue_family(), VK_COMMAND_POOL_CREATE_TRANSIENT_BIT);
  const VkCommandBufferAllocateInfo ai{.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO,
                                       .commandPool = pool,
                                       .level = VK_COMMAND_BUFFER_LEVEL_PRIMARY,
                                       .commandBufferCount = 1};
  VkCommandBuffer cmd = VK_NULL_HANDLE;
  VK_CHECK(vkAllocateCommandBuffers(dev, &ai, &cmd));  // freed with the pool
  const VkCommandBufferBeginInfo bi{.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO,
                                    .flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT};
  VK_CHECK(vkBeginCommandBuffer(cmd, &bi));
  record(cmd);
  VK_CHECK(vkEndCommandBuffer(cmd));
  const UniqueFence fence = create_fence(dev, false);
  const VkCommandBufferSubmitInfo cbi{.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO,
                                      .commandBuffer = cmd};
  const VkSubmitInfo2 si{
      .sType = VK_STRUCTURE_TYPE_SUBMIT_INFO_2, .commandBufferInfoCount = 1, .pCommandBufferInfos = &cbi};
  VK_CHECK(vkQueueSubmit2(ctx.queue(), 1, &si, fence));
  VK_CHECK(vkWaitForFences(dev, 1, fence.address(), VK_TRUE, UINT64_MAX));
}

namespace {
Buffer staging_copy(const Context& ctx, const void* data, VkDeviceSize size) {
  Buffer staging = create_buffer(ctx, size, VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                                 VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT,
                                 0, Lifetime::kStaging);
  std::memcpy(staging.mapped, data, size);
  return staging;
}
}  // namespace

Buffer create_static_buffer(const Context& ctx, const void* data, VkDeviceSize size,
                            VkBufferUsageFlags usage) {
  const Buffer staging = staging_copy(ctx, data, size);
  Buffer b = create_buffer(ctx, size, usage | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                           VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT, 0, Lifetime::kStatic);
  VkPipelineStageFlags2 read_stage = VK_PIPELINE_STAGE_2_NONE;
  VkAccessFlags2 read_access = VK_ACCESS_2_NONE;
  reads_of(usage, read_stage, read_access);
  submit_now(ctx, [&](VkCommandBuffer cmd) {
    const VkBufferCopy region{0, 0, size};
    vkCmdCopyBuffer(cmd, staging.buffer, b.buffer, 1, &region);
    // Copy write -> the reads its usage allows (vertex input, index, uniform, storage), exactly: the
    // fence wait in submit_now covers host-side ordering; this covers the device side for later
    // submissions.
    memory_barrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, read_stage,
                   read_access);
  });
  return b;
}

namespace {
// Levels of a full chain down to 1x1 when linear blits of the format are supported, else 1.
std::uint32_t mip_levels_for(const Context& ctx, VkFormat format, std::uint32_t width, std::uint32_t height) {
  VkFormatProperties fp{};
  vkGetPhysicalDeviceFormatProperties(ctx.physical(), format, &fp);
  const VkFormatFeatureFlags blit = VK_FORMAT_FEATURE_BLIT_SRC_BIT | VK_FORMAT_FEATURE_BLIT_DST_BIT |
                                    VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT;
  std::uint32_t mips = 1;
  if ((fp.optimalTilingFeatures & blit) == blit)
    for (std::uint32_t s = std::max(width, height); s > 1; s >>= 1) ++mips;
  return mips;
}
}  // namespace

Image create_texture(const Context& ctx, std::uint32_t width, std::uint32_t height,
                     const std::uint8_t* rgba) {
  constexpr VkFormat kFormat = VK_FORMAT_R8G8B8A8_UNORM;
  const std::uint32_t mips = mip_levels_for(ctx, kFormat, width, height);
  const Buffer staging = staging_copy(ctx, rgba, VkDeviceSize(width) * height * 4);
  Image img = create_image(ctx, {.format = kFormat,
                                 .extent = {width, height},
                                 .usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT |
                                          VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                                 .mip_levels = mips,
                                 .lifetime = Lifetime::kStatic});
  submit_now(ctx, [&](VkCommandBuffer cmd) {
    // Every level becomes a transfer destination: level 0 for the copy, the others for the blits.
    transition_image(
        cmd, img.image, {},
        {VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_COPY_BIT | VK_PIPELINE_STAGE_2_BLIT_BIT,
         VK_ACCESS_2_TRANSFER_WRITE_BIT});
    const VkBufferImageCopy region{.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1},
                                   .imageExtent = {width, height, 1}};
    vkCmdCopyBufferToImage(cmd, staging.buffer, img.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
    generate_mipmaps(cmd, img.image, {width, height}, mips);
  });
  return img;
}

}  // namespace qs::gpu
