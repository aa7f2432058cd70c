// Every renderer knob in one place, each with the reason for its value (media's are in media/config.h).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include <vulkan/vulkan.h>

namespace qs::render {

// Frames the CPU may run ahead of the device. 3 as in Luna's FrameResource demos: the CPU records
// frame N+2 while the device renders N+1 and frame N's readback is being encoded to PNG.
inline constexpr std::uint32_t kFramesInFlight = 3;

// Colour target: UNORM, and the shader writes the same values as the book's D3D12 UNORM back buffer
// (no gamma), so the picture has the book's look. Textures are sampled as UNORM too.
inline constexpr VkFormat kColorFormat = VK_FORMAT_R8G8B8A8_UNORM;
// Depth formats in order of preference; the first the device can render to and copy is used
// (pick_depth_format). 24-bit first: NVIDIA advises against 32-bit depth (best practices'
// CreateImage-Depth32Format), and on lavapipe X8_D24 gives the same bytes as D32 in all 12 golden
// cases, where D16 moves 1-2 pixels of t5, t6 and t7 by up to 116 (measured against D32 renders on
// the same machine). D32 where there is no X8_D24 (AMD): Vulkan guarantees one of the two. No stencil
// is needed (no shadows or mirrors).
inline constexpr std::array kDepthFormats = {VK_FORMAT_X8_D24_UNORM_PACK32, VK_FORMAT_D32_SFLOAT};

// Luna's static sampler for diffuse maps is anisotropic x8 with wrap; clamped to the device limit.
inline constexpr float kMaxAnisotropy = 8.0f;

// Upper bound on objects in the per-frame object buffer (the scene has 23).
inline constexpr std::uint32_t kMaxObjects = 64;

// Most joints one skin's palette may have: anim::kMaxJoints, the loaders' cap (112 KiB a frame).
inline constexpr std::uint32_t kMaxSkinJoints = 1024;

}  // namespace qs::render
