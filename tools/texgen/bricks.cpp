// Running-bond brick wall: 16 courses of 6 bricks, every other course shifted by half a brick. Both
// counts divide the texture evenly and the course count is even, so the bond continues across edges.
#include <cmath>

#include "textures.h"

namespace qs::texgen {

qs::assets::Image make_bricks() {
  constexpr int kCourses = 16, kPerCourse = 6;
  constexpr float kBrickH = float(kSize) / kCourses, kBrickW = float(kSize) / kPerCourse;  // pixels
  return render([&](float u, float v) -> Rgb {
    const float row_f = v * kCourses;
    const int row = static_cast<int>(std::floor(row_f));
    const float col_f = u * kPerCourse + ((row & 1) ? 0.5f : 0.0f);
    const int col = static_cast<int>(std::floor(col_f)) % kPerCourse;
    // Distance (pixels) from this point to the nearest joint of its brick.
    const float bx = (col_f - std::floor(col_f)) * kBrickW, by = (row_f - std::floor(row_f)) * kBrickH;
    const float edge = std::fmin(std::fmin(bx, kBrickW - bx), std::fmin(by, kBrickH - by));
    // Ragged brick edges: the mortar half-width wobbles between 2 and 4 pixels.
    const float half_joint = 2.0f + 2.0f * fbm(u, v, 32, 3, 11u);
    const float brick = smoothstep(half_joint, half_joint + 1.5f, edge);

    // Each brick its own shade of red-brown; a few are darker (over-fired), a few more orange.
    const float tone = hash01(col, row & (kCourses - 1), 3u), hue = hash01(col, row & (kCourses - 1), 4u);
    const float grain = fbm(u, v, 64, 4, 5u);
    const float spots = smoothstep(0.64f, 0.8f, fbm(u, v, 64, 3, 6u));
    const float light = (0.72f + 0.4f * tone) * (0.8f + 0.35f * grain) * (1.0f - 0.22f * spots);
    // Slight bevel: darker within a few pixels of the joint, like worn brick edges.
    const float bevel = 0.8f + 0.2f * smoothstep(half_joint, half_joint + 6.0f, edge);
    const Rgb b{(0.56f + 0.08f * hue) * light * bevel, (0.25f + 0.06f * hue) * light * bevel,
                (0.17f + 0.02f * tone) * light * bevel};
    const float sand = 0.8f + 0.3f * fbm(u, v, 128, 3, 7u);
    const Rgb m{0.66f * sand, 0.63f * sand, 0.57f * sand};
    return {mix(m.r, b.r, brick), mix(m.g, b.g, brick), mix(m.b, b.b, brick)};
  });
}

}  // namespace qs::texgen
