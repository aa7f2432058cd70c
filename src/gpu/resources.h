// Buffers, images, memory and synchronization2 barrier helpers: plain structs and free functions.
#pragma once

#include <cstdint>
#include <functional>
#include <initializer_list>

#include "gpu/context.h"

namespace qs::gpu {

struct Buffer {
  VkBuffer buffer = VK_NULL_HANDLE;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  VkDeviceSize size = 0;
  void* mapped = nullptr;  // persistently mapped when the memory is host visible
};

struct Image {
  VkImage image = VK_NULL_HANDLE;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  VkImageView view = VK_NULL_HANDLE;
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
};

// Memory is chosen by property flags, never by index. A host-visible buffer is mapped for its lifetime.
std::uint32_t find_memory_type(const Context& ctx, std::uint32_t type_bits, VkMemoryPropertyFlags wanted);
Buffer create_buffer(const Context& ctx, VkDeviceSize size, VkBufferUsageFlags usage,
                     VkMemoryPropertyFlags props);
void destroy(VkDevice device, Buffer& b);
Image create_image(const Context& ctx, const ImageDesc& desc);
void destroy(VkDevice device, Image& img);

// Device-local buffer filled from `data` through a staging buffer (also right on one-heap CPU devices).
Buffer create_static_buffer(const Context& ctx, const void* data, VkDeviceSize size,
                            VkBufferUsageFlags usage);
// Sampled RGBA8 UNORM texture from tightly packed rows, with a full mip chain made by linear blits when
// the format supports it. Ends in SHADER_READ_ONLY_OPTIMAL.
Image create_texture(const Context& ctx, std::uint32_t width, std::uint32_t height, const std::uint8_t* rgba);

// Records `record` into a throwaway command buffer, submits it and waits (UINT64_MAX). Start-up only.
void submit_now(const Context& ctx, const std::function<void(VkCommandBuffer)>& record);

// One image layout transition / dependency, every stage and access spelled out by the caller.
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
void barrier(VkCommandBuffer cmd, std::initializer_list<ImageBarrier> images);
// A global memory dependency (e.g. copy write -> host read before a readback buffer is mapped).
void memory_barrier(VkCommandBuffer cmd, VkPipelineStageFlags2 src_stage, VkAccessFlags2 src_access,
                    VkPipelineStageFlags2 dst_stage, VkAccessFlags2 dst_access);

}  // namespace qs::gpu
