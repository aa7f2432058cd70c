// The compare grid's conservative triangle cull (render/cell_cull.h): what it drops, what it must
// keep (facing away only beyond the margin, a pixel centre within the margin, vertices behind the
// eye, indices it cannot judge) and that the kept triangles stay in their order.
#include "render/cell_cull.h"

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
  const std::vector<glm::vec3> p{{0.1f, 0.1f, 1.0f}, {0.12f, 0.1f, 1.0f}, {0.1f, 0.12f, -1.0f}};
  m[3][3] = 0.0f;
  EXPECT_EQ(cull(p, {0, 2, 1}, kView, m).size(), 3u);
  EXPECT_EQ(cull(p, {0, 1, 2}, kView, m).size(), 3u);
}

TEST(CellCull, KeepsOrderAppendsAndPassesIndicesItCannotJudge) {
  const std::vector<glm::vec3> p{at(1, 1), at(8, 1), at(1, 8), at(8, 8)};
  std::vector<std::uint32_t> out{7};
  //            front      back       out of range  front
  cull_triangles(p, std::vector<std::uint32_t>{0, 1, 2, 0, 2, 1, 0, 1, 9, 1, 3, 2}, glm::mat4(1.0f), kView,
                 out);
  EXPECT_EQ(out, (std::vector<std::uint32_t>{7, 0, 1, 2, 0, 1, 9, 1, 3, 2}));
}

}  // namespace
}  // namespace qs::render
