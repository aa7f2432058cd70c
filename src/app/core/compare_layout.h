// Compare mode's split of the window (issue 21): the grid of cells on the left and, while the overlay's
// panels are shown, a column of its own at the right edge for the lab panel, the stats and the folded
// Keyframes panel, so that no panel but the timeline strip along the bottom covers a cell. With the
// panels hidden (Tab, --no-overlay) the grid takes the whole window, as `render --compare` does.
#pragma once

#include <cstdint>

#include "render/compare_grid.h"

namespace qs::app {

// The column is 30 % of the window's width within these bounds: the lab's plot and the 120 px sphere
// inset side by side need about 280 px, wider columns only widen the plot.
inline constexpr std::uint32_t kLabColumnMin = 280, kLabColumnMax = 420;
inline constexpr float kLabColumnShare = 0.3f;
// A window narrower than the column plus this keeps the whole window for the grid (the panels float
// over it then): cells narrower than this are too small to compare.
inline constexpr std::uint32_t kMinGridWidth = 240;

struct CompareLayout {
  render::CellRect grid;    // the renderer's FrameInput::grid_area
  render::CellRect column;  // the panels' column, right of the grid; width 0: none
};

// Deterministic from the window size, so the renderer (this frame's cells), the overlay (labels, panel
// places) and the screenshot's label stamp agree.
CompareLayout compare_layout(std::uint32_t width, std::uint32_t height, bool panels_shown);

}  // namespace qs::app
