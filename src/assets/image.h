// RGBA8 images and PNG files (libspng). No Vulkan here.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace qs::assets {

struct Image {
  std::uint32_t width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  // width*height*4 bytes, rows top to bottom
};

// Reads any PNG as RGBA8. Throws LoadError("FILE: what is wrong"); refuses images over 16384 px a side
// or 64 megapixels, files over 256 MiB, and headers that claim more pixels than the file could hold.
Image load_png(const std::filesystem::path& path);
// The same from bytes in memory; `name` labels the errors.
Image decode_png(std::string_view bytes, const std::string& name);
// How hard the encoder works. Here (libspng): Small is its defaults (adaptive filters, level 6), Fast
// level 1 with the SUB filter, about 5x faster for rendered frames and ~12% larger. Rendered frames
// are written by media/png_encode.h instead, whose PngEncoding names its own two ways.
enum class PngEffort { Small, Fast };
// Encodes RGBA8 to PNG bytes.
std::vector<std::uint8_t> encode_png(const Image& image, PngEffort effort = PngEffort::Small);
// Writes a PNG atomically (base/atomic_file.h: a hidden temporary next to it, then rename), so a reader
// never sees half a file and an existing file survives a failed write. Throws std::runtime_error naming
// the file.
void save_png(const std::filesystem::path& path, const Image& image, PngEffort effort = PngEffort::Small);

}  // namespace qs::assets
