// Grey cobble stones: periodic Worley cells (8x8 over the texture) with a noise-warped lookup so the
// stones are not polygons, dark gaps where two cells meet, and a rounded top lit from above-left.
#include <cmath>

#include "textures.h"

namespace qs::texgen {

qs::assets::Image make_stone() {
  constexpr int kCells = 8;
  return render([&](float u, float v) -> Rgb {
    // Domain warp: shift the lookup by up to ~0.3 cell with smooth periodic noise.
    const float wu = u + 0.035f * (fbm(u, v, 8, 3, 21u) - 0.5f);
    const float wv = v + 0.035f * (fbm(u, v, 8, 3, 22u) - 0.5f);
    const Cell c = worley(wu, wv, kCells, 23u);
    const float gap = c.f2 - c.f1;  // 0 on the border between two stones
    const float stone = smoothstep(0.04f, 0.11f, gap);
    // Dome: brighter towards the stone's middle and on its upper-left side.
    const Cell up = worley(wu - 0.002f, wv - 0.002f, kCells, 23u);
    const float slope = (up.f2 - up.f1) - gap;  // > 0 where the surface faces up-left
    const float dome = 0.85f + 0.3f * smoothstep(0.02f, 0.6f, gap) + 5.0f * slope;

    const float tone = hash01(c.id_x, c.id_y, 24u), tint = hash01(c.id_x, c.id_y, 25u);
    const float grain = fbm(u, v, 32, 5, 26u);
    const float flecks = smoothstep(0.6f, 0.72f, value_noise(u, v, 256, 27u));
    const float g = (0.42f + 0.2f * tone) * (0.78f + 0.4f * grain) * dome + 0.06f * flecks;
    const float warm = 0.04f * (tint - 0.5f);
    const Rgb s{g * (1.0f + warm), g, g * (1.0f - warm)};
    const float dirt = 0.16f + 0.08f * fbm(u, v, 64, 2, 28u);
    return {mix(dirt, s.r, stone), mix(dirt * 0.95f, s.g, stone), mix(dirt * 0.9f, s.b, stone)};
  });
}

}  // namespace qs::texgen
