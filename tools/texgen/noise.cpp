#include "noise.h"

#include <cmath>

namespace qs::texgen {
namespace {

std::int32_t wrap(std::int32_t i, std::int32_t n) {
  return ((i % n) + n) % n;
}

// Quintic fade: zero first and second derivatives at the lattice points, so no visible grid.
float fade(float t) {
  return t * t * t * (t * (t * 6.0f - 15.0f) + 10.0f);
}

}  // namespace

float hash01(std::int32_t x, std::int32_t y, std::uint32_t seed) {
  std::uint32_t h = static_cast<std::uint32_t>(x) * 0x8da6b343u ^
                    static_cast<std::uint32_t>(y) * 0xd8163841u ^ seed * 0xcb1ab31fu;
  h ^= h >> 16;
  h *= 0x7feb352du;
  h ^= h >> 15;
  h *= 0x846ca68bu;
  h ^= h >> 16;
  return static_cast<float>(h >> 8) * (1.0f / 16777216.0f);
}

float value_noise(float u, float v, int period, std::uint32_t seed) {
  const float x = u * static_cast<float>(period), y = v * static_cast<float>(period);
  const float fx = std::floor(x), fy = std::floor(y);
  const std::int32_t ix = static_cast<std::int32_t>(fx), iy = static_cast<std::int32_t>(fy);
  const float tx = fade(x - fx), ty = fade(y - fy);
  const std::int32_t x0 = wrap(ix, period), x1 = wrap(ix + 1, period);
  const std::int32_t y0 = wrap(iy, period), y1 = wrap(iy + 1, period);
  const float a = mix(hash01(x0, y0, seed), hash01(x1, y0, seed), tx);
  const float b = mix(hash01(x0, y1, seed), hash01(x1, y1, seed), tx);
  return mix(a, b, ty);
}

float fbm(float u, float v, int base_period, int octaves, std::uint32_t seed) {
  float sum = 0.0f, weight = 1.0f, total = 0.0f;
  int period = base_period;
  for (int k = 0; k < octaves; ++k) {
    sum += weight * value_noise(u, v, period, seed + 7919u * static_cast<std::uint32_t>(k));
    total += weight;
    weight *= 0.5f;
    period *= 2;
  }
  return sum / total;
}

Cell worley(float u, float v, int cells, std::uint32_t seed) {
  const float x = u * static_cast<float>(cells), y = v * static_cast<float>(cells);
  const std::int32_t cx = static_cast<std::int32_t>(std::floor(x)),
                     cy = static_cast<std::int32_t>(std::floor(y));
  Cell best{1e9f, 1e9f, 0, 0};
  for (std::int32_t dy = -2; dy <= 2; ++dy)
    for (std::int32_t dx = -2; dx <= 2; ++dx) {
      const std::int32_t gx = cx + dx, gy = cy + dy;
      const std::int32_t wx = wrap(gx, cells), wy = wrap(gy, cells);
      // Feature point kept away from the cell border so stones have a similar size.
      const float px = static_cast<float>(gx) + 0.15f + 0.7f * hash01(wx, wy, seed);
      const float py = static_cast<float>(gy) + 0.15f + 0.7f * hash01(wx, wy, seed + 1u);
      const float d = std::sqrt((px - x) * (px - x) + (py - y) * (py - y));
      if (d < best.f1) {
        best.f2 = best.f1;
        best.f1 = d;
        best.id_x = wx;
        best.id_y = wy;
      } else if (d < best.f2) {
        best.f2 = d;
      }
    }
  return best;
}

}  // namespace qs::texgen
