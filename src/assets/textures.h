// The scene's textures as RGBA8 images: assets/textures/<name>.png, or a generated stand-in.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "assets/image.h"

namespace qs::assets {

// "white" is built in (1x1 white). A missing file gets a 64x64 checker in a colour derived from the
// name, and a line in `notes` saying so; a file that exists but cannot be read throws LoadError.
std::vector<Image> load_textures(const std::vector<std::string>& names, const std::filesystem::path& dir,
                                 std::vector<std::string>& notes);

Image solid_image(std::uint32_t w, std::uint32_t h, std::uint8_t r, std::uint8_t g, std::uint8_t b);
Image checker_image(std::uint32_t size, std::uint32_t cells, const std::uint8_t a[3],
                    const std::uint8_t b[3]);

}  // namespace qs::assets
