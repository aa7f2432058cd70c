// The compare grid's layout, label placement, method colours and CPU labels (see compare_grid.h).
#include "render/compare_grid.h"

#include <algorithm>

namespace qs::render {

namespace {
constexpr int kLabelInset = 4;              // from the cell's corner to the box
constexpr int kLabelPad = 3;                // inside the box
constexpr int kSwatchGap = 4;               // between the swatch and the text
constexpr std::uint64_t kAspectSlack = 97;  // per cent: "at least as wide as the image, within 3 %"
}  // namespace

GridLayout grid_layout(std::uint32_t width, std::uint32_t height, std::size_t count) {
  if (count == 0 || count > kMaxCells) return {};
  const auto n = static_cast<std::uint32_t>(count);
  GridLayout best;
  bool found = false;
  std::uint32_t best_w = 0, best_h = 0;
  for (std::uint32_t cols = 1; cols <= n; ++cols) {
    const std::uint32_t rows = (n + cols - 1) / cols;
    const std::uint64_t gaps_x = std::uint64_t(cols - 1) * kCellGap,
                        gaps_y = std::uint64_t(rows - 1) * kCellGap;
    if (width < gaps_x + std::uint64_t(cols) * kMinCellSide ||
        height < gaps_y + std::uint64_t(rows) * kMinCellSide)
      continue;
    const auto cw = static_cast<std::uint32_t>((width - gaps_x) / cols);
    const auto ch = static_cast<std::uint32_t>((height - gaps_y) / rows);
    const bool wide_enough = std::uint64_t(cw) * height * 100 >= kAspectSlack * std::uint64_t(ch) * width;
    if (!wide_enough) continue;
    const bool better = !found || ch > best_h || (ch == best_h && cols * rows < best.columns * best.rows);
    if (!better) continue;
    found = true;
    best.columns = cols;
    best.rows = rows;
    best_w = cw;
    best_h = ch;
  }
  if (!found) return {};
  for (std::uint32_t i = 0; i < n; ++i)
    best.cells.push_back(
        {(i % best.columns) * (best_w + kCellGap), (i / best.columns) * (best_h + kCellGap), best_w, best_h});
  return best;
}

GridLayout grid_layout(const CellRect& area, std::size_t count) {
  GridLayout g = grid_layout(area.width, area.height, count);
  for (CellRect& c : g.cells) {
    c.x += area.x;
    c.y += area.y;
  }
  return g;
}

LabelPlacement label_placement(const CellRect& cell, std::string_view text) {
  LabelPlacement p;
  const int line = media::text_height(1);
  p.box_x = static_cast<int>(cell.x) + kLabelInset;
  p.box_y = static_cast<int>(cell.y) + kLabelInset;
  p.box_height = line + 2 * kLabelPad;
  p.swatch_side = line - 4;
  p.swatch_x = p.box_x + kLabelPad;
  p.swatch_y = p.box_y + kLabelPad + 2;
  p.text_x = p.swatch_x + p.swatch_side + kSwatchGap;
  p.text_y = p.box_y + kLabelPad;
  p.box_width = p.text_x + media::text_width(text, 1) + kLabelPad - p.box_x;
  // A label that would spill into the next cell is left out (only in tiny windows).
  if (p.box_width + kLabelInset > static_cast<int>(cell.width) ||
      p.box_height + kLabelInset > static_cast<int>(cell.height))
    p.box_width = p.box_height = 0;
  return p;
}

Rgba method_colour(anim::Method m) {
  // Okabe & Ito's colour-blind-safe palette.
  switch (m) {
    case anim::Method::Slerp:
      return {0, 158, 115, 255};  // bluish green
    case anim::Method::Nlerp:
      return {230, 159, 0, 255};  // orange
    case anim::Method::Lerp:
      return {213, 94, 0, 255};  // vermillion
    case anim::Method::Euler:
      return {0, 114, 178, 255};  // blue
    case anim::Method::Matrix:
      return {204, 121, 167, 255};  // reddish purple
    case anim::Method::Squad:
      return {86, 180, 233, 255};  // sky blue
  }
  return {255, 255, 255, 255};
}

Rgba skin_mode_colour(SkinMode m) {
  return m == SkinMode::kDqs ? method_colour(anim::Method::Slerp) : method_colour(anim::Method::Lerp);
}

std::string_view skin_mode_label(SkinMode m) {
  return m == SkinMode::kDqs ? "DQS" : "LBS";
}

std::vector<CellLabel> method_labels(std::span<const anim::Method> methods) {
  std::vector<CellLabel> out;
  for (anim::Method m : methods) out.push_back({anim::method_name(m), method_colour(m)});
  return out;
}

std::vector<CellLabel> skin_labels(std::span<const SkinMode> modes) {
  std::vector<CellLabel> out;
  for (SkinMode m : modes) out.push_back({skin_mode_label(m), skin_mode_colour(m)});
  return out;
}

void stamp_labels(RgbaView image, const GridLayout& layout, std::span<const CellLabel> labels) {
  const std::size_t n = std::min(labels.size(), layout.cells.size());
  for (std::size_t i = 0; i < n; ++i) {
    const LabelPlacement p = label_placement(layout.cells[i], labels[i].text);
    if (p.box_width == 0) continue;
    media::fill_rect(image, p.box_x, p.box_y, p.box_width, p.box_height, kLabelBox);
    media::fill_rect(image, p.swatch_x, p.swatch_y, p.swatch_side, p.swatch_side, labels[i].colour);
    media::draw_text(image, p.text_x, p.text_y, labels[i].text, 1, kLabelText);
  }
}

void stamp_labels(RgbaView image, const GridLayout& layout, std::span<const anim::Method> methods) {
  stamp_labels(image, layout, method_labels(methods));
}

}  // namespace qs::render
