#include "gpu/resources.h"

#include <algorithm>
#include <cstring>

#include "gpu/image_ops.h"

namespace qs::gpu {

std::optional<std::uint32_t> find_memory_type(const Context& ctx, std::uint32_t type_bits,
                                              VkMemoryPropertyFlags wanted) {
  VkPhysicalDeviceMemoryProperties mp{};
  vkGetPhysicalDeviceMemoryProperties(ctx.physical(), &mp);
  for (std::uint32_t i = 0; i < mp.memoryTypeCount; ++i)
    if ((type_bits & (1u << i)) && (mp.memoryTypes[i].propertyFlags & wanted) == wanted) return i;
  return std::nullopt;
}

namespace {
UniqueMemory allocate(const Context& ctx, const VkMemoryRequirements& req, VkMemoryPropertyFlags props,
                      VkMemoryPropertyFlags preferred) {
  std::optional<std::uint32_t> type = find_memory_type(ctx, req.memoryTypeBits, props | preferred);
  if (!type) type = find_memory_type(ctx, req.memoryTypeBits, props);
  if (!type) throw Error("no Vulkan memory type with the required properties");
  const VkMemoryAllocateInfo ai{
      .sType = VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO, .allocationSize = req.size, .memoryTypeIndex = *type};
  VkDeviceMemory mem = VK_NULL_HANDLE;
  VK_CHECK(vkAllocateMemory(ctx.device(), &ai, nullptr, &mem));
  return {ctx.device(), mem};
}

// New memory for `buffer` / `image`, bound at offset 0.
UniqueMemory bind_new_memory(const Context& ctx, VkBuffer buffer, VkMemoryPropertyFlags props,
                             VkMemoryPropertyFlags preferred) {
  VkMemoryRequirements req{};
  vkGetBufferMemoryRequirements(ctx.device(), buffer, &req);
  UniqueMemory mem = allocate(ctx, req, props, preferred);
  VK_CHECK(vkBindBufferMemory(ctx.device(), buffer, mem, 0));
  return mem;
}

UniqueMemory bind_new_memory(const Context& ctx, VkImage image, VkMemoryPropertyFlags props) {
  VkMemoryRequirements req{};
  vkGetImageMemoryRequirements(ctx.device(), image, &req);
  UniqueMemory mem = allocate(ctx, req, props, 0);
  VK_CHECK(vkBindImageMemory(ctx.device(), image, mem, 0));
  return mem;
}
}  // namespace

Buffer create_buffer(const Context& ctx, VkDeviceSize size, VkBufferUsageFlags usage,
                     VkMemoryPropertyFlags props, VkMemoryPropertyFlags preferred) {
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
  b.memory = bind_new_memory(ctx, buffer, props, preferred);
  if (props & VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT)
    VK_CHECK(vkMapMemory(dev, b.memory, 0, VK_WHOLE_SIZE, 0, &b.mapped));  // unmapped by vkFreeMemory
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
  img.memory = bind_new_memory(ctx, image, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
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
                                 VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
  std::memcpy(staging.mapped, data, size);
  return staging;
}
}  // namespace

Buffer create_static_buffer(const Context& ctx, const void* data, VkDeviceSize size,
                            VkBufferUsageFlags usage) {
  const Buffer staging = staging_copy(ctx, data, size);
  Buffer b =
      create_buffer(ctx, size, usage | VK_BUFFER_USAGE_TRANSFER_DST_BIT, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
  submit_now(ctx, [&](VkCommandBuffer cmd) {
    const VkBufferCopy region{0, 0, size};
    vkCmdCopyBuffer(cmd, staging.buffer, b.buffer, 1, &region);
    // Copy write -> every later read (vertex input, index, uniform, storage). The fence wait in
    // submit_now covers host-side ordering; this covers the device side for later submissions.
    memory_barrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                   VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_MEMORY_READ_BIT);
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
                                 .mip_levels = mips});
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
