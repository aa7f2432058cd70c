// Buffers, images and their memory: plain structs that own their Vulkan objects (move-only; members
// are destroyed in reverse order, so memory goes last), the free functions that create them, and
// one-off uploads. Recorded image commands (barriers, blits, mip chains) are in gpu/image_ops.h.
#pragma once

#include <cstdint>
#include <functional>

#include "gpu/allocator.h"
#include "gpu/context.h"
#include "gpu/handle.h"

namespace qs::gpu {

struct Buffer {
  Allocation memory;  // a sub-range of one of the allocator's blocks
  UniqueBuffer buffer;
  VkDeviceSize size = 0;
  void* mapped = nullptr;  // persistently mapped when the memory is host visible
};

struct Image {
  Allocation memory;
  UniqueImage image;
  UniqueImageView view;
  VkFormat format = VK_FORMAT_UNDEFINED;
  VkExtent2D extent{};
  std::uint32_t mip_levels = 1;
  VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
  VkImageAspectFlags aspect = VK_IMAGE_ASPECT_COLOR_BIT;
};

struct ImageDesc {
  VkFormat format = VK_FORMAT_R8G8B8A8_UNORM;
  VkExtent2D extent{};
  VkImageUsageFlags usage = 0;
  VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
  std::uint32_t mip_levels = 1;
  VkImageAspectFlags aspect = VK_IMAGE_ASPECT_COLOR_BIT;
  Lifetime lifetime = Lifetime::kTarget;  // which of the allocator's blocks it goes in
};

// A host-visible buffer is mapped for its lifetime. `preferred` flags are added when some memory type
// has them as well as `props` (e.g. HOST_CACHED for readback). Memory comes from ctx.allocator().
Buffer create_buffer(const Context& ctx, VkDeviceSize size, VkBufferUsageFlags usage,
                     VkMemoryPropertyFlags props, VkMemoryPropertyFlags preferred = 0,
                     Lifetime lifetime = Lifetime::kFrame);
Image create_image(const Context& ctx, const ImageDesc& desc);

// Device-local buffer filled from `data` through a staging buffer (also right on one-heap CPU devices).
Buffer create_static_buffer(const Context& ctx, const void* data, VkDeviceSize size,
                            VkBufferUsageFlags usage);
// Sampled RGBA8 UNORM texture from tightly packed rows, with a full mip chain made by linear blits when
// the format supports it. Ends in SHADER_READ_ONLY_OPTIMAL.
Image create_texture(const Context& ctx, std::uint32_t width, std::uint32_t height, const std::uint8_t* rgba);

// Records `record` into a throwaway command buffer, submits it and waits (UINT64_MAX). Start-up only.
void submit_now(const Context& ctx, const std::function<void(VkCommandBuffer)>& record);

}  // namespace qs::gpu
