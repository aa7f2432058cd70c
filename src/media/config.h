// Every media knob in one place (queues, codecs, size limits), each with the reason for its value.
#pragma once

#include <cstddef>
#include <cstdint>

namespace qs::media {

// Sequence capture: encoded-but-unwritten frames waiting for the PNG worker. When full, the producer
// (the render loop) waits, so memory stays bounded (about 2 MB per 800x600 frame).
inline constexpr std::size_t kPngQueueDepth = 6;

// Video and contact-sheet capture: rendered frames waiting for the encoder thread (as for PNGs: the
// producer waits when it is full, so memory stays bounded).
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

}  // namespace qs::media
