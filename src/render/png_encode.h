// PNG encoding of rendered frames with libdeflate (faster than zlib at the same or better size) or,
// for sequences, run-only deflate (render/run_deflate.h), as
// colour type RGB when every pixel is opaque (the renderer's frames always are: a quarter fewer bytes to
// filter and compress), else RGBA. Reading PNGs stays with libspng (assets/image.h).
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include "assets/image.h"

namespace qs::render {

// Fast: the PAETH filter and run-only deflate (frame sequences, where encoding must keep up with the
// render loop). Small: a filter chosen per row and libdeflate level 6 (single images).
std::vector<std::uint8_t> encode_frame_png(const assets::Image& image,
                                           assets::PngEffort effort = assets::PngEffort::Small);
// Writes it atomically (base/atomic_file.h, no fsync: frames are regenerable). Throws
// std::runtime_error naming the file.
void save_frame_png(const std::filesystem::path& path, const assets::Image& image,
                    assets::PngEffort effort = assets::PngEffort::Small);

}  // namespace qs::render
