// The compare grid's layout (cells, gaps, the aspect rule), label placement and the stamped labels.
#include "render/compare_grid.h"

#include <algorithm>
#include <set>
#include <vector>

#include <gtest/gtest.h>

namespace qs::render {
namespace {

struct Expected {
  std::size_t count;
  std::uint32_t columns, rows, cell_w, cell_h;
};

// Worked out by hand from the rule in compare_grid.h for an 800x600 image with 2 px gaps.
TEST(CompareGrid, LayoutsAt800x600) {
  const Expected cases[] = {
      {1, 1, 1, 800, 600},  // the whole image
      {2, 1, 2, 800, 299},  // one above the other: side by side (399x600) would crop x = ±7
      {3, 2, 2, 399, 299},  // 2x2 with one empty cell: taller than 1x3 (800x198)
      {4, 2, 2, 399, 299}, {5, 2, 3, 399, 198},  // 3x2 (265x299) is narrower than 4:3
      {6, 2, 3, 399, 198},
  };
  for (const Expected& e : cases) {
    SCOPED_TRACE(e.count);
    const GridLayout g = grid_layout(800, 600, e.count);
    EXPECT_EQ(g.columns, e.columns);
    EXPECT_EQ(g.rows, e.rows);
    ASSERT_EQ(g.cells.size(), e.count);
    for (std::size_t i = 0; i < e.count; ++i) {
      const CellRect& c = g.cells[i];
      EXPECT_EQ(c.width, e.cell_w);
      EXPECT_EQ(c.height, e.cell_h);
      EXPECT_EQ(c.x, (i % e.columns) * (e.cell_w + kCellGap));
      EXPECT_EQ(c.y, (i / e.columns) * (e.cell_h + kCellGap));
    }
  }
}

TEST(CompareGrid, WideWindowKeepsCellsAtLeastAsWideAsTheImage) {
  // 1600x900 with six methods: 3x2 cells (532x449) would be narrower than 16:9; 2x3 is 799x298.
  const GridLayout g = grid_layout(1600, 900, 6);
  EXPECT_EQ(g.columns, 2u);
  EXPECT_EQ(g.rows, 3u);
  ASSERT_EQ(g.cells.size(), 6u);
  EXPECT_EQ(g.cells[5].x + g.cells[5].width, 1600u);
  EXPECT_EQ(g.cells[5].y + g.cells[5].height, 900u - 2u);  // 900 - 2 gaps = 896 = 3 x 298 + 2 left over
}

TEST(CompareGrid, CellsInsideApartAndSeparatedByTheGap) {
  for (std::uint32_t w : {64u, 317u, 640u, 1024u, 1920u})
    for (std::uint32_t h : {48u, 211u, 480u, 768u, 1080u})
      for (std::size_t n = 1; n <= kMaxCells; ++n) {
        SCOPED_TRACE(testing::Message() << w << "x" << h << " n=" << n);
        const GridLayout g = grid_layout(w, h, n);
        if (g.cells.empty()) continue;
        for (const CellRect& c : g.cells) {
          EXPECT_LE(c.x + c.width, w);
          EXPECT_LE(c.y + c.height, h);
          EXPECT_GE(c.width, kMinCellSide);
          EXPECT_GE(c.height, kMinCellSide);
          // At least as wide as the image within 3 %: the camera's view is never cropped sideways.
          EXPECT_GE(double(c.width) / c.height, 0.97 * double(w) / h);
        }
        for (std::size_t i = 0; i < g.cells.size(); ++i)
          for (std::size_t j = i + 1; j < g.cells.size(); ++j) {
            const CellRect &a = g.cells[i], &b = g.cells[j];
            const bool apart = a.x + a.width + kCellGap <= b.x || b.x + b.width + kCellGap <= a.x ||
                               a.y + a.height + kCellGap <= b.y || b.y + b.height + kCellGap <= a.y;
            EXPECT_TRUE(apart) << i << " and " << j;
          }
      }
}

TEST(CompareGrid, NoLayoutForNoCellsTooManyOrTooSmall) {
  EXPECT_TRUE(grid_layout(800, 600, 0).cells.empty());
  EXPECT_TRUE(grid_layout(800, 600, kMaxCells + 1).cells.empty());
  EXPECT_TRUE(grid_layout(15, 600, 1).cells.empty());
  EXPECT_TRUE(grid_layout(40, 40, 6).cells.empty());  // 6 rows of 16 px do not fit in 40
  EXPECT_EQ(grid_layout(16, 16, 1).cells.size(), 1u);
}

TEST(CompareGrid, LabelBoxHoldsSwatchAndTextInsideTheCell) {
  const CellRect cell{401, 200, 399, 198};
  const LabelPlacement p = label_placement(cell, "matrix");
  EXPECT_GT(p.box_width, 0);
  EXPECT_GE(p.box_x, 401);
  EXPECT_GE(p.box_y, 200);
  EXPECT_LE(p.box_x + p.box_width, 401 + 399);
  EXPECT_LE(p.box_y + p.box_height, 200 + 198);
  EXPECT_GE(p.text_x, p.swatch_x + p.swatch_side);
  EXPECT_EQ(p.text_x + media::text_width("matrix", 1) < p.box_x + p.box_width, true);
  EXPECT_LE(p.text_y + media::text_height(1), p.box_y + p.box_height);
  // A cell too small for its label gets none.
  EXPECT_EQ(label_placement({0, 0, 30, 30}, "matrix").box_width, 0);
}

TEST(CompareGrid, MethodColoursAreDistinct) {
  std::set<Rgba> colours;
  for (anim::Method m : anim::kAllMethods) colours.insert(method_colour(m));
  EXPECT_EQ(colours.size(), anim::kAllMethods.size());
}

TEST(CompareGrid, StampedLabelsStayInTheirCellsAndDiffer) {
  const int w = 200, h = 150;
  std::vector<std::uint8_t> px(std::size_t(w) * h * 4, 128);
  const GridLayout g = grid_layout(w, h, 4);
  ASSERT_EQ(g.cells.size(), 4u);
  const anim::Method methods[] = {anim::Method::Slerp, anim::Method::Nlerp, anim::Method::Euler,
                                  anim::Method::Squad};
  stamp_labels({px, w, h}, g, methods);
  std::vector<std::uint8_t> again(px.size(), 128);
  stamp_labels({again, w, h}, g, methods);
  EXPECT_EQ(px, again);  // deterministic
  // Every changed pixel lies in some cell's label box; each box has its method's swatch colour.
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const std::uint8_t* p = &px[(std::size_t(y) * w + x) * 4];
      if (std::all_of(p, p + 4, [](std::uint8_t v) { return v == 128; })) continue;
      bool in_box = false;
      for (std::size_t i = 0; i < 4; ++i) {
        const LabelPlacement l = label_placement(g.cells[i], anim::method_name(methods[i]));
        in_box |= x >= l.box_x && x < l.box_x + l.box_width && y >= l.box_y && y < l.box_y + l.box_height;
      }
      EXPECT_TRUE(in_box) << x << "," << y;
    }
  for (std::size_t i = 0; i < 4; ++i) {
    const LabelPlacement l = label_placement(g.cells[i], anim::method_name(methods[i]));
    const std::uint8_t* s = &px[(std::size_t(l.swatch_y + 1) * w + l.swatch_x + 1) * 4];
    const Rgba c = method_colour(methods[i]);
    EXPECT_TRUE(std::equal(c.begin(), c.begin() + 3, s)) << i;
  }
  // The text differs per cell (its first three letters, swatch excluded).
  const auto box_bytes = [&](std::size_t i) {
    const LabelPlacement l = label_placement(g.cells[i], anim::method_name(methods[i]));
    std::vector<std::uint8_t> out;
    for (int y = 0; y < l.box_height; ++y)
      for (int x = l.text_x; x < l.text_x + 24; ++x)
        out.push_back(px[(std::size_t(l.box_y + y) * w + x) * 4]);
    return out;
  };
  EXPECT_NE(box_bytes(0), box_bytes(1));
  EXPECT_NE(box_bytes(2), box_bytes(3));
}

}  // namespace
}  // namespace qs::render
