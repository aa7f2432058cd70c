// The three procedural scene textures (deterministic, tileable, 512x512 RGBA8).
#pragma once

#include <string>
#include <vector>

#include "assets/image.h"

namespace qs::texgen {

constexpr std::uint32_t kSize = 512;

qs::assets::Image make_bricks();  // running-bond red-brown bricks with mortar (the columns)
qs::assets::Image make_stone();   // grey cobble stones (the box and the spheres)
qs::assets::Image make_tile();    // square floor tiles with grout

// The file names under assets/textures and their generators, in a fixed order.
struct Texture {
  const char* file;
  qs::assets::Image (*make)();
};
const std::vector<Texture>& all_textures();

// Helper for the generators: calls shade(u, v) for every pixel centre, u, v in [0, 1), and stores its
// RGB (each 0..1, clamped) with alpha 255.
struct Rgb {
  float r, g, b;
};
template <typename F>
qs::assets::Image render(F&& shade);

}  // namespace qs::texgen

#include "render.inl"
