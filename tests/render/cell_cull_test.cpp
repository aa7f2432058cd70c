// The compare grid's conservative triangle cull (render/cell_cull.h): what it drops, what it must
// keep (facing away only beyond the margin, a pixel centre within the margin, vertices behind the
// eye, indices it cannot judge) and that the kept triangles stay in their order.
#include "render/cell_cull.h"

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
  // The box ends 1/100 of a pixel short of the centre x = 3.5: within kCullMargin, so kept.
  const float x = 3.5f - 0.01f;
  ASSERT_LT(0.01f, kCullMargin);
  const std::vector<glm::vec3> p{at(2.6f, 1), at(x, 1), at(2.6f, 4)};
  EXPECT_EQ(cull(p, {0, 1, 2}).size(), 3u);
  const std::vector<glm::vec3> q{at(2.6f, 1), at(3.5f - 2.0f * kCullMargin, 1), at(2.6f, 4)};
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

TEST(CellCull, KeepsExactlyTheTrianglesWhoseGrownBoxHoldsACentre) {
  // Random small front-facing triangles, culled in one call (so the cull's four-vertex path runs too):
  // kept if and only if their box grown by kCullMargin holds a pixel centre, counted here one centre at
  // a time in double (coordinates within 1e-3 px of a margin's edge are left out: float may round
  // either way there; so are slivers, whose facing is the margin's to decide).
  std::mt19937 rng(21);
  std::uniform_real_distribution<float> where(1.0f, 9.0f), size(0.05f, 1.2f);
  std::vector<glm::vec3> p;
  std::vector<std::uint32_t> idx;
  std::vector<bool> holds;
  while (holds.size() < 4000) {
    const float x = where(rng), y = where(rng), w = size(rng), h = size(rng);
    const double x0 = x, x1 = double(x) + w, y0 = y, y1 = double(y) + h, m = kCullMargin;
    bool near_edge = false, any = false;
    for (int i = 0; i < 10; ++i)
      for (int j = 0; j < 10; ++j) {
        const double cx = i + 0.5, cy = j + 0.5;
        for (double e : {cx - x0 + m, x1 + m - cx, cy - y0 + m, y1 + m - cy}) near_edge |= std::abs(e) < 1e-3;
        any |= x0 - m <= cx && cx <= x1 + m && y0 - m <= cy && cy <= y1 + m;
      }
    if (near_edge) continue;
    const auto first = static_cast<std::uint32_t>(p.size());
    p.insert(p.end(), {at(x, y), at(x + w, y), at(x, y + h)});  // clockwise on screen
    idx.insert(idx.end(), {first, first + 1, first + 2});
    holds.push_back(any);
  }
  const std::vector<std::uint32_t> out = cull(p, idx);
  std::vector<bool> kept(holds.size(), false);
  for (std::size_t t = 0; t + 2 < out.size(); t += 3) kept[out[t] / 3] = true;
  int n_kept = 0;
  for (std::size_t t = 0; t < holds.size(); ++t) {
    EXPECT_EQ(kept[t], holds[t]) << "triangle " << t << " at " << p[3 * t].x << ", " << p[3 * t].y;
    n_kept += kept[t] ? 1 : 0;
  }
  EXPECT_GT(n_kept, 500);  // both outcomes were exercised
  EXPECT_LT(n_kept, 3500);
}

TEST(CellCull, KeepsATriangleSpanningTensOfThousandsOfPixels) {
  // Its vertices lie between pixel centres 2^15 pixels apart: no wrap-around may make them look alike.
  const float far = 32768.0f;
  const std::vector<glm::vec3> p{at(0.7f, 0.7f), at(0.7f + far, 0.7f), at(0.7f, 0.7f + far)};
  EXPECT_EQ(cull(p, {0, 1, 2}).size(), 3u);
}

}  // namespace
}  // namespace qs::render
