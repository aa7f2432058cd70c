// sin and cos on [0, π/2] by Taylor polynomials, for the sampler's slerp (θ ≤ π/2 after the shortest-path
// flip, and u·θ stays in that range). Truncation error < 1.4e-9 (sin, next term x¹³/13!) and < 4.8e-10
// (cos, x¹⁴/14!) at π/2 — below float rounding — at a fraction of the cost of two libm calls.
#pragma once

namespace qs::math {

inline void sin_cos_quarter(float x, float& s, float& c) {
  const float x2 = x * x;
  s = x * (1.0f +
           x2 * (-1.0f / 6 +
                 x2 * (1.0f / 120 + x2 * (-1.0f / 5040 + x2 * (1.0f / 362880 + x2 * (-1.0f / 39916800))))));
  c = 1.0f +
      x2 * (-0.5f +
            x2 * (1.0f / 24 + x2 * (-1.0f / 720 +
                                    x2 * (1.0f / 40320 + x2 * (-1.0f / 3628800 + x2 * (1.0f / 479001600))))));
}

}  // namespace qs::math
