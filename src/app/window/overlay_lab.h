// The interpolation lab in the overlay (issues 13, 21): the panel shown in compare mode (the Clips menu,
// a checkbox per method, the angular-speed plot |ω(t)| over the whole clip with the current time marked,
// and the inset with the forward axis's path on the unit sphere), and the method labels over the compare
// grid's cells. Widgets only: the curves come precomputed (core/lab_curves.h), the selection goes through the
// WindowState helpers.
#pragma once

#include <span>
#include <string>

#include <imgui.h>

#include "anim/clip.h"
#include "app/core/lab_curves.h"
#include "app/core/window_state.h"
#include "app/window/overlay_panels.h"
#include "render/compare_grid.h"

namespace qs::app {

// The lab panel, `width` pixels wide with its bottom-left corner at `bottom_left`: the Clips menu
// (`clip_name`: the bundled clip playing, "" for another file), a checkbox per method, the |ω(t)| plot
// with tick values, a caption, a hover read-out and click-to-seek, the forward-axis sphere with
// equal-time rings, and each method's |ω| now; the plot's and the sphere's heights times `scale` (1 at a
// 600-pixel-high window, less in smaller ones). Returns its rectangle.
PanelRect draw_lab_panel(WindowState& state, const LabCurves& curves, const anim::Clip& clip,
                         const std::string& clip_name, ImVec2 bottom_left, float width, float scale = 1.0f);

// Each cell's label (colour swatch and name: a method's or a skinning's) where render::stamp_labels puts
// it in the screenshots, on ImGui's background list (behind the panels, drawn with the overlay hidden too).
void draw_cell_labels(const render::GridLayout& grid, std::span<const render::CellLabel> labels);

}  // namespace qs::app
