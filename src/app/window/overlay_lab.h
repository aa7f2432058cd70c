// The interpolation lab in the overlay (issue 13): the panel shown in compare mode (a checkbox per
// method, the angular-speed plot |ω(t)| over the whole clip with the current time marked, and the inset
// with the forward axis's path on the unit sphere), and the method labels over the compare grid's
// cells. Widgets only: the curves come precomputed (core/lab_curves.h), the selection goes through the
// WindowState helpers.
#pragma once

#include <span>

#include "anim/clip.h"
#include "app/core/lab_curves.h"
#include "app/core/window_state.h"
#include "app/window/overlay_panels.h"
#include "render/compare_grid.h"

namespace qs::app {

// The lab panel, anchored at the bottom-left (or with `right`, the bottom-right) corner just above
// `bottom` (the timeline strip's top). Returns its rectangle.
PanelRect draw_lab_panel(WindowState& state, const LabCurves& curves, const anim::Clip& clip, float bottom,
                         bool right);

// Each cell's label (method colour swatch and name) where render::stamp_labels puts it in the
// screenshots, on ImGui's background list (behind the panels, drawn with the overlay hidden too).
void draw_cell_labels(const render::GridLayout& grid, std::span<const anim::Method> methods);

}  // namespace qs::app
