// Floor tiles: 4x4 square tiles of 128 pixels, light marbled ceramic with grey grout. Joints sit on
// the texture edges so repeated copies join into one continuous floor.
#include <cmath>

#include "textures.h"

namespace qs::texgen {

qs::assets::Image make_tile() {
  constexpr int kTiles = 4;
  constexpr float kTilePx = float(kSize) / kTiles;
  return render([&](float u, float v) -> Rgb {
    const float tx = u * kTiles, ty = v * kTiles;
    const int ix = static_cast<int>(std::floor(tx)), iy = static_cast<int>(std::floor(ty));
    const float bx = (tx - std::floor(tx)) * kTilePx, by = (ty - std::floor(ty)) * kTilePx;
    const float edge = std::fmin(std::fmin(bx, kTilePx - bx), std::fmin(by, kTilePx - by));
    const float tile = smoothstep(3.0f, 4.5f, edge);
    const float bevel = 0.88f + 0.12f * smoothstep(3.0f, 10.0f, edge);

    // Marble: thin bright and dark veins where warped noise crosses 0.5.
    const float w = fbm(u, v, 4, 5, 31u);
    const float vein = std::fabs(fbm(u + 0.2f * w, v + 0.2f * w, 8, 4, 32u) - 0.5f);
    const float veins = 1.0f - smoothstep(0.0f, 0.02f, vein);
    const float tone = hash01(ix, iy, 33u);
    const float base = (0.74f + 0.08f * tone) * (0.93f + 0.1f * fbm(u, v, 64, 3, 34u));
    const float l = (base - 0.09f * veins) * bevel;
    const Rgb t{l * 1.0f, l * 0.98f, l * 0.94f};
    const float grout = 0.38f + 0.08f * fbm(u, v, 128, 2, 35u);
    return {mix(grout, t.r, tile), mix(grout, t.g, tile), mix(grout * 0.97f, t.b, tile)};
  });
}

}  // namespace qs::texgen
