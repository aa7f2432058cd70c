// Every renderer knob in one place, each with the reason for its value (media's are in media/config.h).
#pragma once

#include <cstdint>

#include <vulkan/vulkan.h>

namespace qs::render {

// Frames the CPU may run ahead of the device. 3 as in Luna's FrameResource demos: the CPU records
// frame N+2 while the device renders N+1 and frame N's readback is being encoded to PNG.
inline constexpr std::uint32_t kFramesInFlight = 3;

// Colour target: UNORM, and the shader writes the same values as the book's D3D12 UNORM back buffer
// (no gamma), so the picture has the book's look. Textures are sampled as UNORM too.
inline constexpr VkFormat kColorFormat = VK_FORMAT_R8G8B8A8_UNORM;
// 32-bit float depth: supported everywhere as an attachment, no stencil needed (no shadows/mirrors).
inline constexpr VkFormat kDepthFormat = VK_FORMAT_D32_SFLOAT;

// Luna's static sampler for diffuse maps is anisotropic x8 with wrap; clamped to the device limit.
inline constexpr float kMaxAnisotropy = 8.0f;

// Upper bound on objects in the per-frame object buffer (the scene has 23).
inline constexpr std::uint32_t kMaxObjects = 64;

}  // namespace qs::render
