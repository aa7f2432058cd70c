// Every renderer knob in one place, each with the reason for its value.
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

// Sequence capture: encoded-but-unwritten frames waiting for the PNG worker. When full, the render
// loop waits, so memory stays bounded (about 2 MB per 800x600 frame).
inline constexpr std::size_t kPngQueueDepth = 6;

// Video and contact-sheet capture: rendered frames waiting for the encoder thread (as for PNGs: the
// render loop waits when it is full, so memory stays bounded).
inline constexpr std::size_t kVideoQueueDepth = 6;
// H.264: x264's "medium" preset at CRF 20 (a little better than its default 23: the skull's fine
// texture and thin edges smear first), which encodes faster than lavapipe renders on two cores.
inline constexpr const char* kH264Preset = "medium";
inline constexpr int kH264Crf = 20;
// VP9 at constant quality CRF 32 (libvpx's scale, about H.264's 20 here) with speed 4 of 0..8: slower
// settings cost several times the time for a few per cent of size.
inline constexpr int kVp9Crf = 32;
inline constexpr int kVp9CpuUsed = 4;
// A GIF's palette comes from the whole clip, which is held as RGB until the last frame: at most 1 GiB
// (e.g. 480 frames of 480x270 take 178 MiB), so a mistyped range cannot exhaust memory.
inline constexpr std::size_t kGifMaxClipBytes = std::size_t(1) << 30;
// Encoded files are built in memory before the atomic write: at most 2 GiB.
inline constexpr std::size_t kVideoMaxFileBytes = std::size_t(2) << 30;
// Contact sheets at most 16384 px a side and 64 megapixels: what assets::load_png reads back, and a
// sheet of a mistyped range is refused before rendering rather than allocated.
inline constexpr std::uint64_t kContactSheetMaxSide = 16384;
inline constexpr std::uint64_t kContactSheetMaxPixels = std::uint64_t(64) << 20;

}  // namespace qs::render
