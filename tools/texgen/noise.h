// Periodic (tileable) noise for the procedural textures. Only +, *, floor and sqrt are used, all exactly
// rounded in IEEE arithmetic, so the output is bit-identical across optimisation levels and machines.
#pragma once

#include <cstdint>

namespace qs::texgen {

// Integer hash of a lattice point to [0, 1).
float hash01(std::int32_t x, std::int32_t y, std::uint32_t seed);

// Value noise in [0, 1] with a lattice of period x period cells over the unit square: (u, v) and
// (u + 1, v) give the same value, so a texture sampled on [0, 1)^2 wraps seamlessly.
float value_noise(float u, float v, int period, std::uint32_t seed);

// Fractal sum of value_noise: octave k has period base_period * 2^k and weight 0.5^k; result in [0, 1].
float fbm(float u, float v, int base_period, int octaves, std::uint32_t seed);

// Periodic Worley (cellular) noise: one jittered feature point per cell of a cells x cells grid.
// f1/f2: distances (in cell units) to the nearest and second nearest point; id: the nearest cell,
// wrapped into [0, cells)^2, so the same stone gets the same id on both sides of an edge.
struct Cell {
  float f1, f2;
  std::int32_t id_x, id_y;
};
Cell worley(float u, float v, int cells, std::uint32_t seed);

inline float clamp01(float x) {
  return x < 0.0f ? 0.0f : (x > 1.0f ? 1.0f : x);
}
inline float mix(float a, float b, float t) {
  return a + (b - a) * t;
}
inline float smoothstep(float e0, float e1, float x) {
  const float t = clamp01((x - e0) / (e1 - e0));
  return t * t * (3.0f - 2.0f * t);
}

}  // namespace qs::texgen
