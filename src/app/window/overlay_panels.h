// The overlay's ImGui panels: stats, playback (timeline, play/pause, speed, compare), the keyframe table
// with add / delete / edit / revert / save (its editing parts: overlay_editor.h), the controls help (a
// popup), the keyframe file's error, and in compare mode the interpolation lab (overlay_lab.h). Only
// widgets here: every action goes through WindowState helpers or LiveKeyframes, which are unit-tested.
#pragma once

#include <vector>

#include <glm/mat4x4.hpp>

#include "anim/clip.h"
#include "app/core/file_watcher.h"
#include "app/core/lab_curves.h"
#include "app/core/live_keyframes.h"
#include "app/core/window_state.h"
#include "render/compare_grid.h"

namespace qs::app {

// The controls, one per line ("key  action"); shared by --help and the help panel.
extern const char* const kControlsHelp;

// Where a panel was drawn this frame, in window pixels (reported in --report's "overlay").
struct PanelRect {
  const char* name = "";
  float x = 0, y = 0, width = 0, height = 0;
};

// A compact layout re-anchored every frame from the window size: one line of stats at the top left with
// the interactive-mode checkbox (I) after it and the rotation drawn this frame (q and axis + angle) under
// it, the collapsible Keyframes panel at the right edge (wider while V shows its rotations as quaternions
// or roll-pitch-yaw), the slim timeline strip (with the Controls popup behind `?`) along the bottom. In
// compare mode with `lab` given, the panels go into `column` (compare_layout.h's, beside the grid: the
// interpolation lab's panel at its bottom above the strip, overlay_lab.h, the stats above it, the folded
// Keyframes panel at its top); without one (width 0: a small window) the lab sits at the bottom left.
// Returns the rectangles of the panels drawn.
std::vector<PanelRect> draw_panels(WindowState& state, LiveKeyframes& keys, FileWatcher& watcher,
                                   const WindowStats& stats, const LabCurves* lab = nullptr,
                                   const render::CellRect& column = {});

// The translation path over the whole clip as a polyline and, at each key, a small axis gizmo (x red,
// y green, z blue) showing the key's rotation, projected with `view_proj` into a `width` x `height`
// window. Drawn on ImGui's background list: behind the panels, never in the scene image.
void draw_motion_path(const anim::Clip& clip, float time, const glm::mat4& view_proj, float width,
                      float height);

}  // namespace qs::app
