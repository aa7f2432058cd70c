// The interpolation lab's small multiples (issue 13): one image split into a grid of cells, one per
// interpolation method, each cell the whole scene from the same camera with that method's skull (or,
// with --compare-skin, one per skinning of a skinned model: LBS | DQS, issue 22). The
// renderer draws the cells (FrameInput::cells); this file holds what the renderer, the headless capture
// and the window's overlay must agree on: where the cells are, where each label goes, and the colour of
// each method (labels here, curves in the overlay's plots).
#pragma once

#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "anim/compare.h"
#include "media/text_stamp.h"
#include "render/scene.h"

namespace qs::render {

// The label colours and images are media's (media/text_stamp.h stamps the text).
using media::Rgba;
using media::RgbaView;

// One cell per method at most.
inline constexpr std::size_t kMaxCells = anim::kAllMethods.size();
// Pixels between cells (and the remainder at the right and bottom edge), cleared to kGapColour so the
// cells read as separate pictures; a cell's own background is the scene's clear colour.
inline constexpr std::uint32_t kCellGap = 2;
inline constexpr Rgba kGapColour{24, 24, 28, 255};
// The smallest cell the grid makes: below it, a window that small shows one ordinary view instead.
inline constexpr std::uint32_t kMinCellSide = 16;

struct CellRect {
  std::uint32_t x = 0, y = 0, width = 0, height = 0;
};

struct GridLayout {
  std::uint32_t columns = 0, rows = 0;
  std::vector<CellRect> cells;  // row by row, left to right; empty: `count` cells do not fit
};

// `count` (1..kMaxCells) equal cells in a width x height image. The projection keeps the camera's
// vertical field of view, so a cell narrower than the image's aspect would crop the sides of the scene
// (the skull at x = ±7): of the layouts with `columns` in 1..count and rows = ceil(count / columns), the
// ones whose cells are at least as wide (width/height) as the image, within 3 %, are candidates; the
// tallest cells win (the skull is drawn largest), then the fewest empty cells. 800x600: 2 methods 1x2
// (one above the other), 3-4 methods 2x2, 5-6 methods 2 columns x 3 rows. Deterministic; cells smaller
// than kMinCellSide on a side give an empty layout.
GridLayout grid_layout(std::uint32_t width, std::uint32_t height, std::size_t count);
// The same grid in the rectangle `area` of a larger image (the window's compare mode leaves a column for
// its panels): grid_layout(area.width, area.height, count) moved by (area.x, area.y), so those cells
// hold exactly the pixels of a `render --compare` image of the area's size.
GridLayout grid_layout(const CellRect& area, std::size_t count);

// Where a cell's label goes: an opaque box at the cell's top-left corner holding a colour swatch (the
// method's colour) and the text, in image pixels. Shared by the CPU stamp below and the window overlay,
// which draws the same boxes with ImGui (the same ProggyClean 13 px font).
struct LabelPlacement {
  int box_x = 0, box_y = 0, box_width = 0, box_height = 0;
  int swatch_x = 0, swatch_y = 0, swatch_side = 0;
  int text_x = 0, text_y = 0;
};
LabelPlacement label_placement(const CellRect& cell, std::string_view text);
inline constexpr Rgba kLabelBox{16, 16, 20, 255};
inline constexpr Rgba kLabelText{255, 255, 255, 255};

// A distinct colour per method (slerp green: the product's), the same in labels and plots.
Rgba method_colour(anim::Method m);

// A skinning's colour (LBS vermillion like lerp, DQS bluish green like slerp: the linear blend and the
// rigid one) and its label, "LBS" or "DQS".
Rgba skin_mode_colour(SkinMode m);
std::string_view skin_mode_label(SkinMode m);

// One cell's label: its text and swatch colour.
struct CellLabel {
  std::string_view text;  // a method's or a skinning's name: static strings
  Rgba colour{};
};
std::vector<CellLabel> method_labels(std::span<const anim::Method> methods);
std::vector<CellLabel> skin_labels(std::span<const SkinMode> modes);

// Stamps each cell's label (labels[i] in layout.cells[i]) into a read-back RGBA image of the layout's
// size. Deterministic: the same image and labels give the same bytes.
void stamp_labels(RgbaView image, const GridLayout& layout, std::span<const CellLabel> labels);
// The same with each cell's method name and colour.
void stamp_labels(RgbaView image, const GridLayout& layout, std::span<const anim::Method> methods);

}  // namespace qs::render
