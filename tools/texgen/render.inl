// Template body of qs::texgen::render (see textures.h).
#pragma once

#include <cmath>

#include "noise.h"

namespace qs::texgen {

template <typename F>
qs::assets::Image render(F&& shade) {
  qs::assets::Image img;
  img.width = img.height = kSize;
  img.rgba.resize(std::size_t(kSize) * kSize * 4);
  const float inv = 1.0f / static_cast<float>(kSize);
  auto to8 = [](float c) { return static_cast<std::uint8_t>(std::lround(clamp01(c) * 255.0f)); };
  for (std::uint32_t y = 0; y < kSize; ++y)
    for (std::uint32_t x = 0; x < kSize; ++x) {
      const Rgb c = shade((static_cast<float>(x) + 0.5f) * inv, (static_cast<float>(y) + 0.5f) * inv);
      std::uint8_t* p = &img.rgba[(std::size_t(y) * kSize + x) * 4];
      p[0] = to8(c.r);
      p[1] = to8(c.g);
      p[2] = to8(c.b);
      p[3] = 255;
    }
  return img;
}

}  // namespace qs::texgen
