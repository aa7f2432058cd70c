// RGBA8 images and PNG files (libspng). No Vulkan here.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

namespace qs::assets {

struct Image {
  std::uint32_t width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  // width*height*4 bytes, rows top to bottom
};

// Reads any PNG as RGBA8. Throws LoadError("FILE: what is wrong"); refuses images over 16384 px a side.
Image load_png(const std::filesystem::path& path);
// Encodes RGBA8 to PNG bytes.
std::vector<std::uint8_t> encode_png(const Image& image);
// Writes a PNG atomically: to "<path>.tmp-<pid>" first, then rename, so a reader never sees half a file
// and an existing file survives a failed write. Throws std::runtime_error naming the file.
void save_png(const std::filesystem::path& path, const Image& image);

}  // namespace qs::assets
