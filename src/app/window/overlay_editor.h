// The Keyframes panel's editing parts (overlay_panels.cpp draws the panel and its table): the two fixed
// lines at its top (loop, the Clips menu showing the file, Revert; the problem, the unsaved state or the
// Reload / Keep mine conflict), the
// selected key's editor (time, translation, scale with its uniform lock, rotation in the chosen display,
// interpolation), the action buttons (Revert on the file's line; Add after, Delete, Save), the script hook's
// focus= into a field, and the one-line text and row-wrapping helpers the panels share.
#pragma once

#include <string>

#include <imgui.h>

#include "app/core/file_watcher.h"
#include "app/core/live_keyframes.h"
#include "app/core/window_state.h"

namespace qs::app {

// How one_line draws: its colour (nullptr: the text colour); `frame_height`: as tall as a button, for a
// line that sometimes holds buttons; `shadow`: a dark shadow under it (text on the scene, no panel);
// `reserve`: pixels left free at the right for a button after it.
struct LineStyle {
  const ImVec4* color = nullptr;
  bool frame_height = false;
  bool shadow = false;
  float reserve = 0.0f;
};
// `text` on exactly one line whatever its length: up to its first newline, clipped with "..." to the
// width left, the whole text as a tooltip (and in the log: StatusLog). Blank when empty: the line is
// always there, so nothing under it moves when a message comes or goes.
void one_line(const std::string& text, const LineStyle& style = {});
// SameLine() when an item `width` pixels wide still fits on the current row, so rows wrap at any size.
void flow(float width);
float button_width(const char* label);

// Before the Keyframes panel's Begin: a focus= request selects its key, unfolds the panel and the
// editor, and picks the display that has the field (axis-angle or quaternion; the scale lock for scale
// or scale.x|y|z). A request for a key that does not exist is dropped, said in the status line.
void prepare_field_focus(WindowState& s, const LiveKeyframes& keys);
// The panel's top lines: loop, the Clips menu (the file name as its preview, starred while edited),
// Revert; then the problem, else "edited, not saved", else blank.
void editor_header(WindowState& s, LiveKeyframes& keys, const FileWatcher& watcher);
// `name` and `star` (the mark of unsaved edits) as the Clips menu shows them in `room` pixels: a name too
// long for that is cut to whole UTF-8 characters and "...", never the star.
std::string fit_file_name(std::string name, const std::string& star, float room);
// The panel width (window padding included) whose first line holds loop, the whole file name with the
// star of unsaved edits, and Revert; keyframe_panel widens a narrow panel to it, up to the 800x600 width.
float editor_header_width(const LiveKeyframes& keys);
// The selected key's fields; a change goes through LiveKeyframes::edit, a drag as one undo step.
void key_editor(WindowState& s, LiveKeyframes& keys);
// Add after / Delete / Save (disabled while nothing changed).
void key_actions(WindowState& s, LiveKeyframes& keys);

}  // namespace qs::app
