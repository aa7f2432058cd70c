// Text stamped into CPU images (RGBA8, rows top to bottom): labels under contact-sheet frames, method
// names on comparison grids. The glyphs are Dear ImGui's built-in ProggyClean font (the overlay's font),
// rasterised on the CPU from ImGui's font atlas: no GPU, no display, no font file on disk. The output is
// deterministic (the atlas is baked from data compiled into libimgui).
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string_view>

namespace qs::media {

// An RGBA8 image the caller owns: width * height * 4 bytes, row-major, top row first.
struct RgbaView {
  std::span<std::uint8_t> pixels;
  int width = 0;
  int height = 0;
};

using Rgba = std::array<std::uint8_t, 4>;

// Height in pixels of one line of text at `scale`, descenders included (the font is 13 px; scale
// multiplies it by nearest-neighbour, so labels stay crisp in PNG, GIF and video frames).
int text_height(int scale);
// Width in pixels of `text` (ASCII; other bytes draw as '?') at `scale`.
int text_width(std::string_view text, int scale);

// Blends `text` over the image with its top-left corner at (x, y), colour `colour` (alpha = opacity);
// glyph pixels outside the image are clipped. Pixels keep their alpha channel.
void draw_text(RgbaView image, int x, int y, std::string_view text, int scale, Rgba colour);

// Fills the rectangle [x, x + w) × [y, y + h), clipped to the image, with `colour` (opaque).
void fill_rect(RgbaView image, int x, int y, int w, int h, Rgba colour);

}  // namespace qs::media
