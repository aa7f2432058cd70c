#include "gpu/resources.h"

#include <algorithm>
#include <cstring>
#include <vector>

namespace qs::gpu {

std::uint32_t find_memory_type(const Context& ctx, std::uint32_t type_bits, VkMemoryPropertyFlags wanted) {
  VkPhysicalDeviceMemoryProperties mp{};
  vkGetPhysicalDeviceMemoryProperties(ctx.physical(), &mp);
  for (std::uint32_t i = 0; i < mp.memoryTypeCount; ++i)
    if ((type_bits & (1u << i)) && (mp.memoryTypes[i].propertyFlags & wanted) == wanted) return i;
  throw Error("no Vulkan memory type with the required properties");
}

namespace {
VkDeviceMemory allocate(const Context& ctx, const VkMemoryRequirements& req, VkMemoryPropertyFlags props) {
  VkMemoryAllocateInfo ai{.sType = VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO,
                          .allocationSize = req.size,
                          .memoryTypeIndex = find_memory_type(ctx, req.memoryTypeBits, props)};
  VkDeviceMemory mem = VK_NULL_HANDLE;
  check(vkAllocateMemory(ctx.device(), &ai, nullptr, &mem), "vkAllocateMemory");
  return mem;
}
}  // namespace

Buffer create_buffer(const Context& ctx, VkDeviceSize size, VkBufferUsageFlags usage,
                     VkMemoryPropertyFlags props) {
  Buffer b;
  b.size = size;
  VkBufferCreateInfo ci{.sType = VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO,
                        .size = size,
                        .usage = usage,
                        .sharingMode = VK_SHARING_MODE_EXCLUSIVE};
  check(vkCreateBuffer(ctx.device(), &ci, nullptr, &b.buffer), "vkCreateBuffer");
  VkMemoryRequirements req{};
  vkGetBufferMemoryRequirements(ctx.device(), b.buffer, &req);
  try {
    b.memory = allocate(ctx, req, props);
    check(vkBindBufferMemory(ctx.device(), b.buffer, b.memory, 0), "vkBindBufferMemory");
    if (props & VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT)
      check(vkMapMemory(ctx.device(), b.memory, 0, VK_WHOLE_SIZE, 0, &b.mapped), "vkMapMemory");
  } catch (...) {
    destroy(ctx.device(), b);
    throw;
  }
  return b;
}

void destroy(VkDevice device, Buffer& b) {
  if (b.buffer) vkDestroyBuffer(device, b.buffer, nullptr);
  if (b.memory) vkFreeMemory(device, b.memory, nullptr);  // unmaps implicitly
  b = Buffer{};
}

Image create_image(const Context& ctx, const ImageDesc& d) {
  Image img;
  img.format = d.format;
  img.extent = d.extent;
  img.mip_levels = d.mip_levels;
  img.samples = d.samples;
  img.aspect = d.aspect;
  VkImageCreateInfo ci{.sType = VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO,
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
  check(vkCreateImage(ctx.device(), &ci, nullptr, &img.image), "vkCreateImage");
  try {
    VkMemoryRequirements req{};
    vkGetImageMemoryRequirements(ctx.device(), img.image, &req);
    img.memory = allocate(ctx, req, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
    check(vkBindImageMemory(ctx.device(), img.image, img.memory, 0), "vkBindImageMemory");
    VkImageViewCreateInfo vi{.sType = VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO,
                             .image = img.image,
                             .viewType = VK_IMAGE_VIEW_TYPE_2D,
                             .format = d.format,
                             .subresourceRange = {d.aspect, 0, d.mip_levels, 0, 1}};
    check(vkCreateImageView(ctx.device(), &vi, nullptr, &img.view), "vkCreateImageView");
  } catch (...) {
    destroy(ctx.device(), img);
    throw;
  }
  return img;
}

void destroy(VkDevice device, Image& img) {
  if (img.view) vkDestroyImageView(device, img.view, nullptr);
  if (img.image) vkDestroyImage(device, img.image, nullptr);
  if (img.memory) vkFreeMemory(device, img.memory, nullptr);
  img = Image{};
}

void submit_now(const Context& ctx, const std::function<void(VkCommandBuffer)>& record) {
  VkDevice dev = ctx.device();
  VkCommandPoolCreateInfo pci{.sType = VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO,
                              .flags = VK_COMMAND_POOL_CREATE_TRANSIENT_BIT,
                              .queueFamilyIndex = ctx.queue_family()};
  VkCommandPool pool = VK_NULL_HANDLE;
  check(vkCreateCommandPool(dev, &pci, nullptr, &pool), "vkCreateCommandPool");
  VkFence fence = VK_NULL_HANDLE;
  try {
    VkCommandBufferAllocateInfo ai{.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO,
                                   .commandPool = pool,
                                   .level = VK_COMMAND_BUFFER_LEVEL_PRIMARY,
                                   .commandBufferCount = 1};
    VkCommandBuffer cmd = VK_NULL_HANDLE;
    check(vkAllocateCommandBuffers(dev, &ai, &cmd), "vkAllocateCommandBuffers");
    VkCommandBufferBeginInfo bi{.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO,
                                .flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT};
    check(vkBeginCommandBuffer(cmd, &bi), "vkBeginCommandBuffer");
    record(cmd);
    check(vkEndCommandBuffer(cmd), "vkEndCommandBuffer");
    VkFenceCreateInfo fci{.sType = VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    check(vkCreateFence(dev, &fci, nullptr, &fence), "vkCreateFence");
    VkCommandBufferSubmitInfo cbi{.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO,
                                  .commandBuffer = cmd};
    VkSubmitInfo2 si{
        .sType = VK_STRUCTURE_TYPE_SUBMIT_INFO_2, .commandBufferInfoCount = 1, .pCommandBufferInfos = &cbi};
    check(vkQueueSubmit2(ctx.queue(), 1, &si, fence), "vkQueueSubmit2");
    check(vkWaitForFences(dev, 1, &fence, VK_TRUE, UINT64_MAX), "vkWaitForFences");
  } catch (...) {
    if (fence) vkDestroyFence(dev, fence, nullptr);
    vkDestroyCommandPool(dev, pool, nullptr);
    throw;
  }
  vkDestroyFence(dev, fence, nullptr);
  vkDestroyCommandPool(dev, pool, nullptr);
}

Buffer create_static_buffer(const Context& ctx, const void* data, VkDeviceSize size,
                            VkBufferUsageFlags usage) {
  Buffer staging = create_buffer(ctx, size, VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                                 VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
  std::memcpy(staging.mapped, data, size);
  Buffer b;
  try {
    b = create_buffer(ctx, size, usage | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                      VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
    submit_now(ctx, [&](VkCommandBuffer cmd) {
      const VkBufferCopy region{0, 0, size};
      vkCmdCopyBuffer(cmd, staging.buffer, b.buffer, 1, &region);
      // Copy write -> every later read (vertex input, index, uniform, storage). The fence wait in
      // submit_now covers host-side ordering; this covers the device side for later submissions.
      memory_barrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                     VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_MEMORY_READ_BIT);
    });
  } catch (...) {
    destroy(ctx.device(), staging);
    destroy(ctx.device(), b);
    throw;
  }
  destroy(ctx.device(), staging);
  return b;
}

Image create_texture(const Context& ctx, std::uint32_t width, std::uint32_t height,
                     const std::uint8_t* rgba) {
  constexpr VkFormat kFormat = VK_FORMAT_R8G8B8A8_UNORM;
  VkFormatProperties fp{};
  vkGetPhysicalDeviceFormatProperties(ctx.physical(), kFormat, &fp);
  const VkFormatFeatureFlags blit = VK_FORMAT_FEATURE_BLIT_SRC_BIT | VK_FORMAT_FEATURE_BLIT_DST_BIT |
                                    VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT;
  const bool can_blit = (fp.optimalTilingFeatures & blit) == blit;
  std::uint32_t mips = 1;
  if (can_blit)
    for (std::uint32_t s = std::max(width, height); s > 1; s >>= 1) ++mips;

  const VkDeviceSize size = VkDeviceSize(width) * height * 4;
  Buffer staging = create_buffer(ctx, size, VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                                 VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
  std::memcpy(staging.mapped, rgba, size);
  Image img;
  try {
    img = create_image(ctx, {.format = kFormat,
                             .extent = {width, height},
                             .usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT |
                                      VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                             .mip_levels = mips});
    submit_now(ctx, [&](VkCommandBuffer cmd) {
      // Every level becomes a transfer destination: level 0 for the copy, the others for the blits.
      barrier(cmd, {{.image = img.image,
                     .dst_stage = VK_PIPELINE_STAGE_2_COPY_BIT | VK_PIPELINE_STAGE_2_BLIT_BIT,
                     .dst_access = VK_ACCESS_2_TRANSFER_WRITE_BIT,
                     .new_layout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL}});
      const VkBufferImageCopy region{.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1},
                                     .imageExtent = {width, height, 1}};
      vkCmdCopyBufferToImage(cmd, staging.buffer, img.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1,
                             &region);
      // Each level i is blitted from level i-1, which first becomes a transfer source.
      std::int32_t w = static_cast<std::int32_t>(width), h = static_cast<std::int32_t>(height);
      for (std::uint32_t i = 1; i < mips; ++i) {
        barrier(cmd, {{.image = img.image,
                       .src_stage = VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                       .src_access = VK_ACCESS_2_TRANSFER_WRITE_BIT,
                       .dst_stage = VK_PIPELINE_STAGE_2_BLIT_BIT,
                       .dst_access = VK_ACCESS_2_TRANSFER_READ_BIT,
                       .old_layout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                       .new_layout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                       .base_mip = i - 1,
                       .mip_count = 1}});
        const std::int32_t nw = std::max(w / 2, 1), nh = std::max(h / 2, 1);
        VkImageBlit2 region2{.sType = VK_STRUCTURE_TYPE_IMAGE_BLIT_2,
                             .srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, i - 1, 0, 1},
                             .srcOffsets = {{0, 0, 0}, {w, h, 1}},
                             .dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, i, 0, 1},
                             .dstOffsets = {{0, 0, 0}, {nw, nh, 1}}};
        VkBlitImageInfo2 bi{.sType = VK_STRUCTURE_TYPE_BLIT_IMAGE_INFO_2,
                            .srcImage = img.image,
                            .srcImageLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                            .dstImage = img.image,
                            .dstImageLayout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                            .regionCount = 1,
                            .pRegions = &region2,
                            .filter = VK_FILTER_LINEAR};
        vkCmdBlitImage2(cmd, &bi);
        w = nw;
        h = nh;
      }
      // Levels 0..mips-2 are TRANSFER_SRC now, the last one TRANSFER_DST; all become shader-readable.
      if (mips > 1)
        barrier(cmd, {{.image = img.image,
                       .src_stage = VK_PIPELINE_STAGE_2_BLIT_BIT,
                       .src_access = VK_ACCESS_2_NONE,
                       .dst_stage = VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                       .dst_access = VK_ACCESS_2_SHADER_SAMPLED_READ_BIT,
                       .old_layout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                       .new_layout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                       .base_mip = 0,
                       .mip_count = mips - 1}});
      barrier(cmd, {{.image = img.image,
                     .src_stage = VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                     .src_access = VK_ACCESS_2_TRANSFER_WRITE_BIT,
                     .dst_stage = VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                     .dst_access = VK_ACCESS_2_SHADER_SAMPLED_READ_BIT,
                     .old_layout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                     .new_layout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                     .base_mip = mips - 1,
                     .mip_count = 1}});
    });
  } catch (...) {
    destroy(ctx.device(), staging);
    destroy(ctx.device(), img);
    throw;
  }
  destroy(ctx.device(), staging);
  return img;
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

}  // namespace qs::gpu
