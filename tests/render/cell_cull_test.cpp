// The compare grid's conservative triangle cull (render/cell_cull.h): what it drops, what it must
// keep (facing away only beyond the margin, a pixel centre within the margin, vertices behind the
// eye, indices it cannot judge) and that the kept triangles stay in their order.
#include "render/cell_cull.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

namespace qs::render {
namespace {

// A 10x10 viewport and an identity transform: a position is its own clip coordinate (w = 1), so a
// vertex at framebuffer pixel (sx, sy) is at NDC (sx / 5 - 1, sy / 5 - 1).
constexpr CullViewport kView{.width = 10.0f, .height = 10.0f};
glm::vec3 at(float sx, float sy) {
  return {sx / 5.0f - 1.0f, sy / 5.0f - 1.0f, 0.5f};
}

std::vector<std::uint32_t> cull(const std::vector<glm::vec3>& p, const std::vector<std::uint32_t>& idx,
                                const CullViewport& v = kView, const glm::mat4& m = glm::mat4(1.0f)) {
  std::vector<std::uint32_t> out;
  cull_triangles(p, idx, m, v, out);
  return out;
}

TEST(CellCull, KeepsFrontFacingAndDropsBackFacing) {
  // Clockwise on screen (y down) is front-facing with VK_FRONT_FACE_CLOCKWISE.
  const std::vector<glm::vec3> p{at(1, 1), at(8, 1), at(1, 8)};
  EXPECT_EQ(cull(p, {0, 1, 2}), (std::vector<std::uint32_t>{0, 1, 2}));
  EXPECT_TRUE(cull(p, {0, 2, 1}).empty());
  CullViewport ccw = kView;
  ccw.front_clockwise = false;
  EXPECT_TRUE(cull(p, {0, 1, 2}, ccw).empty());
  EXPECT_EQ(cull(p, {0, 2, 1}, ccw), (std::vector<std::uint32_t>{0, 2, 1}));
}

TEST(CellCull, KeepsNearlyDegenerateTrianglesEitherWay) {
  // Collinear within a hundredth of a pixel: its facing is not for the CPU to decide.
  const std::vector<glm::vec3> p{at(1, 1.5f), at(8, 1.5f), at(4, 1.51f)};
  EXPECT_EQ(cull(p, {0, 1, 2}).size(), 3u);
  EXPECT_EQ(cull(p, {0, 2, 1}).size(), 3u);
}

TEST(CellCull, DropsTrianglesBetweenPixelCentres) {
  // Pixel centres are at i + 0.5: x in [2.6, 3.4] holds none, [2.3, 2.7] holds 2.5.
  const std::vector<glm::vec3> p{at(2.6f, 1), at(3.4f, 1), at(2.6f, 4),
                                 at(2.3f, 1), at(2.7f, 1), at(2.3f, 4)};
  EXPECT_TRUE(cull(p, {0, 1, 2}).empty());
  EXPECT_EQ(cull(p, {3, 4, 5}).size(), 3u);
  CullViewport msaa = kView;
  msaa.single_sample = false;  // samples are not at the centres: kept
  EXPECT_EQ(cull(p, {0, 1, 2}, msaa).size(), 3u);
}

TEST(CellCull, KeepsACentreWithinTheMargin) {
  // The triangle's vertical edge is 1/100 of a pixel short of the centres x = 3.5: within
  // kCullMargin, so kept (by the box test and the centre-by-centre one).
  const float x = 3.5f - 0.01f;
  ASSERT_LT(0.01f, kCullMargin);
  const std::vector<glm::vec3> p{at(2.6f, 1), at(x, 1), at(x, 4)};
  EXPECT_EQ(cull(p, {0, 1, 2}).size(), 3u);
  const float far = 3.5f - 2.0f * kCullMargin;
  const std::vector<glm::vec3> q{at(2.6f, 1), at(far, 1), at(far, 4)};
  EXPECT_TRUE(cull(q, {0, 1, 2}).empty());
}

TEST(CellCull, KeepsTrianglesWithAVertexBehindTheEye) {
  // w = -1 for the third vertex: clipping decides, not the projected box or facing.
  glm::mat4 m(1.0f);
  m[2][3] = 1.0f;  // w = z (+1 for the first two vertices, -1 for the third)
  std::vector<glm::vec3> p{{0.1f, 0.1f, 1.0f}, {0.12f, 0.1f, 1.0f}, {0.1f, 0.12f, -1.0f}};
  m[3][3] = 0.0f;
  for (int pass = 0; pass < 2; ++pass) {  // three vertices, then eight (the four-vertex path)
    EXPECT_EQ(cull(p, {0, 2, 1}, kView, m).size(), 3u);
    EXPECT_EQ(cull(p, {0, 1, 2}, kView, m).size(), 3u);
    p.resize(8, p[0]);
  }
}

TEST(CellCull, KeepsOrderAppendsAndPassesIndicesItCannotJudge) {
  const std::vector<glm::vec3> p{at(1, 1), at(8, 1), at(1, 8), at(8, 8)};
  std::vector<std::uint32_t> out{7};
  //            front      back       out of range  front
  cull_triangles(p, std::vector<std::uint32_t>{0, 1, 2, 0, 2, 1, 0, 1, 9, 1, 3, 2}, glm::mat4(1.0f), kView,
                 out);
  EXPECT_EQ(out, (std::vector<std::uint32_t>{7, 0, 1, 2, 0, 1, 9, 1, 3, 2}));
}

// Whether the triangle (pixels, double) covers the pixel centre (cx, cy): inside or on every edge, in
// either winding.
bool covers(const double (&x)[3], const double (&y)[3], double cx, double cy) {
  bool above = true, below = true;
  for (int k = 0; k < 3; ++k) {
    const int l = (k + 1) % 3;
    const double e = (x[l] - x[k]) * (cy - y[k]) - (y[l] - y[k]) * (cx - x[k]);
    above = above && e >= 0.0;
    below = below && e <= 0.0;
  }
  return above || below;
}

TEST(CellCull, KeepsEveryTriangleThatCoversACentreWithItsVerticesMovedByTheMargin) {
  // Random small front-facing triangles, culled in one call (so the four-vertex path runs too). A
  // triangle must be kept if, with each vertex moved by up to kCullMargin per axis (the corners of
  // that square and random points in it, 16 tries), it covers a pixel centre: counted here one
  // centre at a time in double. And it must be dropped if its box grown by the margin holds no centre.
  std::mt19937 rng(21);
  std::uniform_real_distribution<float> where(1.0f, 9.0f), size(-1.2f, 1.2f);
  std::uniform_real_distribution<double> jitter(-kCullMargin, kCullMargin);
  std::vector<glm::vec3> p;
  std::vector<std::uint32_t> idx;
  std::vector<int> must;  // 1: must be kept, -1: must be dropped, 0: either
  for (int n = 0; n < 6000; ++n) {
    const float x0 = where(rng), y0 = where(rng);
    const float xs[3] = {x0, x0 + size(rng), x0 + size(rng)}, ys[3] = {y0, y0 + size(rng), y0 + size(rng)};
    const auto first = static_cast<std::uint32_t>(p.size());
    for (int k = 0; k < 3; ++k) p.push_back(at(xs[k], ys[k]));
    idx.insert(idx.end(), {first, first + 1, first + 2});
    idx.insert(idx.end(), {first, first + 2, first + 1});  // the other winding: one of the two faces us
    const double m = kCullMargin;
    bool covered = false, box = false;
    for (int i = 0; i < 10; ++i)
      for (int j = 0; j < 10; ++j) {
        const double cx = i + 0.5, cy = j + 0.5;
        box |= std::min({xs[0], xs[1], xs[2]}) - m <= cx && cx <= std::max({xs[0], xs[1], xs[2]}) + m &&
               std::min({ys[0], ys[1], ys[2]}) - m <= cy && cy <= std::max({ys[0], ys[1], ys[2]}) + m;
        for (int t = 0; t < 16 && !covered; ++t) {
          double jx[3], jy[3];
          for (int k = 0; k < 3; ++k) {
            jx[k] = xs[k] + (t < 4 ? ((t & 1) ? m : -m) : jitter(rng));
            jy[k] = ys[k] + (t < 4 ? ((t & 2) ? m : -m) : jitter(rng));
          }
          covered = covers(jx, jy, cx, cy);
        }
      }
    must.push_back(covered ? 1 : box ? 0 : -1);
  }
  const std::vector<std::uint32_t> out = cull(p, idx);
  std::vector<bool> kept(must.size(), false);
  for (std::size_t t = 0; t + 2 < out.size(); t += 3) kept[out[t] / 3] = true;
  int n_kept = 0, n_dropped_in_box = 0;
  for (std::size_t t = 0; t < must.size(); ++t) {
    if (must[t] != 0) {
      EXPECT_EQ(kept[t], must[t] > 0) << "triangle " << t << " at " << p[3 * t].x << ", " << p[3 * t].y;
    }
    n_kept += kept[t] ? 1 : 0;
    n_dropped_in_box += must[t] == 0 && !kept[t] ? 1 : 0;
  }
  EXPECT_GT(n_kept, 1000);  // both outcomes were exercised,
  EXPECT_LT(n_kept, 5000);
  EXPECT_GT(n_dropped_in_box, 200);  // and the centre-by-centre test dropped some the box kept
}

TEST(CellCull, KeepsATriangleSpanningTensOfThousandsOfPixels) {
  // Its vertices lie between pixel centres 2^15 pixels apart: no wrap-around may make them look alike.
  const float far = 32768.0f;
  const std::vector<glm::vec3> p{at(0.7f, 0.7f), at(0.7f + far, 0.7f), at(0.7f, 0.7f + far)};
  EXPECT_EQ(cull(p, {0, 1, 2}).size(), 3u);
}

}  // namespace
}  // namespace qs::render
