// Text stamped into CPU images with ImGui's built-in font (see text_stamp.h).
#include "media/text_stamp.h"

#include <algorithm>
#include <cmath>
#include <mutex>

#include <imgui.h>

namespace qs::media {
namespace {

// ImGui's font atlas, built once: the default font (ProggyClean, 13 px) as an 8-bit coverage texture.
// ImFontAtlas needs no ImGui context; it is built under a once-flag so that PNG and video workers may
// label frames from any thread.
struct Font {
  ImFontAtlas atlas;
  ImFont* font = nullptr;
  unsigned char* pixels = nullptr;
  int width = 0, height = 0;

  Font() {
    font = atlas.AddFontDefault();
    atlas.GetTexDataAsAlpha8(&pixels, &width, &height);
  }
};

const Font& font() {
  static const Font f;  // thread-safe initialisation (C++11 magic statics)
  return f;
}

const ImFontGlyph& glyph(char c) {
  const Font& f = font();
  const auto code = static_cast<unsigned char>(c);
  const ImWchar wc = (code >= 32 && code < 127) ? static_cast<ImWchar>(code) : ImWchar('?');
  return *f.font->FindGlyph(wc);
}

void blend(std::uint8_t* px, Rgba colour, unsigned coverage) {
  const unsigned a = colour[3] * coverage / 255;
  for (int ch = 0; ch < 3; ++ch)
    px[ch] = static_cast<std::uint8_t>((colour[ch] * a + px[ch] * (255 - a) + 127) / 255);
}

// Draws one glyph with its pen position at (pen_x, top); returns nothing, clips to the image.
void draw_glyph(RgbaView image, int pen_x, int top, const ImFontGlyph& g, int scale, Rgba colour) {
  const Font& f = font();
  const int u0 = static_cast<int>(std::lround(g.U0 * f.width)),
            v0 = static_cast<int>(std::lround(g.V0 * f.height));
  const int gw = static_cast<int>(std::lround((g.U1 - g.U0) * f.width));
  const int gh = static_cast<int>(std::lround((g.V1 - g.V0) * f.height));
  const int ox = pen_x + static_cast<int>(std::lround(g.X0)) * scale;
  const int oy = top + static_cast<int>(std::lround(g.Y0)) * scale;
  for (int gy = 0; gy < gh * scale; ++gy) {
    const int y = oy + gy;
    if (y < 0 || y >= image.height) continue;
    for (int gx = 0; gx < gw * scale; ++gx) {
      const int x = ox + gx;
      if (x < 0 || x >= image.width) continue;
      const unsigned coverage = f.pixels[(v0 + gy / scale) * f.width + (u0 + gx / scale)];
      if (coverage == 0) continue;
      blend(&image.pixels[(static_cast<std::size_t>(y) * image.width + x) * 4], colour, coverage);
    }
  }
}

}  // namespace

int text_height(int scale) {
  // The font's line height (13) leaves descenders one row below it; a label box must hold them.
  static const int rows = [] {
    float bottom = font().font->FontSize;
    for (char c = 32; c < 127; ++c) bottom = std::max(bottom, glyph(c).Y1);
    return static_cast<int>(std::ceil(bottom));
  }();
  return rows * scale;
}

int text_width(std::string_view text, int scale) {
  float w = 0;
  for (char c : text) w += glyph(c).AdvanceX;
  return static_cast<int>(std::lround(w)) * scale;
}

void draw_text(RgbaView image, int x, int y, std::string_view text, int scale, Rgba colour) {
  float pen = 0;
  for (char c : text) {
    const ImFontGlyph& g = glyph(c);
    if (g.Visible) draw_glyph(image, x + static_cast<int>(std::lround(pen)) * scale, y, g, scale, colour);
    pen += g.AdvanceX;
  }
}

void fill_rect(RgbaView image, int x, int y, int w, int h, Rgba colour) {
  const int x0 = std::max(x, 0), y0 = std::max(y, 0);
  const int x1 = std::min(x + w, image.width), y1 = std::min(y + h, image.height);
  for (int py = y0; py < y1; ++py)
    for (int px = x0; px < x1; ++px)
      std::copy(colour.begin(), colour.end(),
                &image.pixels[(static_cast<std::size_t>(py) * image.width + px) * 4]);
}

}  // namespace qs::media
