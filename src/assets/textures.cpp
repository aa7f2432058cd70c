#include "assets/textures.h"

#include <algorithm>
#include <functional>

namespace qs::assets {

Image solid_image(std::uint32_t w, std::uint32_t h, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  Image img{w, h, {}};
  img.rgba.resize(std::size_t(w) * h * 4);
  for (std::size_t i = 0; i < img.rgba.size(); i += 4) {
    img.rgba[i] = r;
    img.rgba[i + 1] = g;
    img.rgba[i + 2] = b;
    img.rgba[i + 3] = 255;
  }
  return img;
}

Image checker_image(std::uint32_t size, std::uint32_t cells, const std::uint8_t a[3],
                    const std::uint8_t b[3]) {
  Image img = solid_image(size, size, 0, 0, 0);
  const std::uint32_t cell = std::max<std::uint32_t>(1, size / cells);
  for (std::uint32_t y = 0; y < size; ++y)
    for (std::uint32_t x = 0; x < size; ++x) {
      const std::uint8_t* c = ((x / cell + y / cell) % 2) ? b : a;
      std::uint8_t* p = &img.rgba[(std::size_t(y) * size + x) * 4];
      p[0] = c[0];
      p[1] = c[1];
      p[2] = c[2];
    }
  return img;
}

std::vector<Image> load_textures(const std::vector<std::string>& names, const std::filesystem::path& dir,
                                 std::vector<std::string>& notes) {
  std::vector<Image> out;
  for (const std::string& name : names) {
    if (name == "white") {
      out.push_back(solid_image(1, 1, 255, 255, 255));
      continue;
    }
    const std::filesystem::path file = dir / (name + ".png");
    std::error_code ec;
    if (std::filesystem::exists(file, ec)) {
      out.push_back(load_png(file));
      continue;
    }
    const std::size_t h = std::hash<std::string>{}(name);
    const std::uint8_t a[3] = {std::uint8_t(128 + (h & 63)), std::uint8_t(128 + ((h >> 6) & 63)),
                               std::uint8_t(128 + ((h >> 12) & 63))};
    const std::uint8_t b[3] = {std::uint8_t(a[0] / 2), std::uint8_t(a[1] / 2), std::uint8_t(a[2] / 2)};
    out.push_back(checker_image(64, 8, a, b));
    notes.push_back(file.string() + " not found: using a generated checker");
  }
  return out;
}

}  // namespace qs::assets
