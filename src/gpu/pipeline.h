// SPIR-V loading and graphics pipeline creation for dynamic rendering (no render passes).
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include "gpu/handle.h"

namespace qs::gpu {

// Reads a .spv file; throws Error("FILE: ...") if it is missing or not SPIR-V.
UniqueShaderModule load_shader(VkDevice device, const std::filesystem::path& spv);

// Handles here are borrowed: the caller keeps them alive until create_graphics_pipeline returns.
struct PipelineDesc {
  VkShaderModule vertex = VK_NULL_HANDLE;
  const VkSpecializationInfo* vertex_constants = nullptr;  // the vertex shader's constant_ids, if any
  VkShaderModule fragment = VK_NULL_HANDLE;
  VkPipelineLayout layout = VK_NULL_HANDLE;
  std::vector<VkVertexInputBindingDescription> bindings;
  std::vector<VkVertexInputAttributeDescription> attributes;
  VkFormat color_format = VK_FORMAT_R8G8B8A8_UNORM;
  VkFormat depth_format = VK_FORMAT_D32_SFLOAT;
  VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
  VkCullModeFlags cull = VK_CULL_MODE_BACK_BIT;
  VkFrontFace front_face = VK_FRONT_FACE_COUNTER_CLOCKWISE;
  VkColorComponentFlags color_write_mask = VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT |
                                           VK_COLOR_COMPONENT_B_BIT | VK_COLOR_COMPONENT_A_BIT;
};

// Triangle list, depth test LESS with writes, no blending (colour channels per color_write_mask),
// viewport and scissor dynamic.
UniquePipeline create_graphics_pipeline(VkDevice device, const PipelineDesc& desc);

}  // namespace qs::gpu
