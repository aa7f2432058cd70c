#include "app/window/overlay_panels.h"

#include <algorithm>
#include <cstdio>
#include <span>
#include <string>
#include <vector>

#include <imgui.h>

#include "app/core/clip_menu.h"
#include "app/window/overlay_editor.h"
#include "app/window/overlay_lab.h"

namespace qs::app {

const char* const kControlsHelp =
    "W/S/A/D     move the camera (10 units/s while held)\n"
    "left drag   look around (0.25 deg/pixel)\n"
    "R           reset the camera to the start view\n"
    "Space       pause / resume\n"
    "[ / ]       halve / double the playback speed\n"
    "Left/Right  step 1/30 s back / forward (paused)\n"
    "Home        restart the animation\n"
    "F2          toggle 4x MSAA\n"
    "F12         save a screenshot PNG (scene only)\n"
    "M           show / hide the motion path\n"
    "I           interactive mode: trilinear filtering while the camera moves\n"
    "V           rotations in the keyframe table: axis + degrees / quaternion / roll-pitch-yaw\n"
    "C           compare interpolation methods side by side (the lab panel)\n"
    "N           the next bundled demonstration clip: skull, turns, pitch, twist (the skinned\n"
    "            rig; the Clips menu: click the file name in the Keyframes panel; unsaved edits\n"
    "            are asked about first)\n"
    "K           a skinned model: linear blend / dual-quaternion skinning\n"
    "L           a skinned model: LBS and DQS side by side\n"
    "Tab         show / hide the overlay\n"
    "Ctrl+Z      undo a keyframe edit (add, delete, reload and Revert too)\n"
    "Ctrl+Shift+Z, Ctrl+Y  redo\n"
    "Ctrl+S      save the keyframes\n"
    "Ctrl+click  type a value into a field (Enter confirms, Esc cancels)\n"
    "Esc         cancel the text entry, else close the ? help or the prompt, else quit;\n"
    "            with unsaved edits Esc and the close button ask Save / Discard / Cancel\n"
    "            (--quit-after and SIGINT/SIGTERM quit without asking)";

namespace {

const ImVec4 kErrorColor{1.0f, 0.45f, 0.4f, 1.0f};
constexpr float kMargin = 6.0f;
// Fixed, anchored panels: placed every frame from the viewport (so a resize or Tab re-anchors them),
// never moved by hand, never saved to imgui.ini.
constexpr ImGuiWindowFlags kAnchored = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
                                       ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_AlwaysAutoResize |
                                       ImGuiWindowFlags_NoFocusOnAppearing;

void record_panel(std::vector<PanelRect>& out, const char* name) {
  const ImVec2 p = ImGui::GetWindowPos(), sz = ImGui::GetWindowSize();
  out.push_back({name, p.x, p.y, sz.x, sz.y});
}

// The overlay's switch for L: LBS | DQS side by side.
void compare_skin_toggle(WindowState& s) {
  bool on = s.compare_skin;
  if (ImGui::Checkbox("LBS | DQS", &on)) toggle_compare_skin(s);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("the same pose skinned both ways, side by side (L)");
}

// Interactive mode (the I key) as a small checkbox after the stats, on their line when it fits within
// `wrap`: it hides a few hundred pixels of the scene, where a row of its own in the timeline strip would
// hide a whole 800-pixel-wide row (the overlay's 20 % budget at 800x600, tests/window).

void interactive_toggle(WindowState& s, float wrap) {
  const char* label = "interactive";
  const ImGuiStyle& style = ImGui::GetStyle();
  const float width = ImGui::GetFrameHeight() + style.ItemInnerSpacing.x + ImGui::CalcTextSize(label).x;
  const float right = ImGui::GetWindowPos().x + style.WindowPadding.x + wrap;
  if (ImGui::GetItemRectMax().x + style.ItemSpacing.x + width <= right) ImGui::SameLine();
  bool on = s.interactive;
  if (ImGui::Checkbox(label, &on)) toggle_interactive(s);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(
        "I: while the camera moves, trilinear instead of anisotropic filtering (faster);\n"
        "the frame after it stops is the exact picture again");
}

// Text with a dark shadow one pixel down and right, wrapped at `wrap` pixels from the cursor.
void shadowed_text(const char* text, float wrap) {
  const ImVec2 at = ImGui::GetCursorScreenPos();
  ImGui::GetWindowDrawList()->AddText(ImGui::GetFont(), ImGui::GetFontSize(), ImVec2(at.x + 1, at.y + 1),
                                      IM_COL32(0, 0, 0, 200), text, nullptr, wrap);
  ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + wrap);
  ImGui::TextUnformatted(text);
  ImGui::PopTextWrapPos();
}

// The overlay's switch for K: "skinning  (o) LBS  ( ) DQS" (a skinned model's vertex shader).
void skin_switch(WindowState& s) {
  shadowed_text("skinning", 200.0f);
  ImGui::SameLine();
  if (ImGui::RadioButton("LBS", !s.skin_dqs)) s.skin_dqs = false;
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("linear blend skinning (K switches)");
  ImGui::SameLine();
  if (ImGui::RadioButton("DQS", s.skin_dqs)) s.skin_dqs = true;
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("dual-quaternion skinning: keeps a twisted joint's volume (K)");
}

// One line of stats at the top left, as shadowed text without a panel behind it (it hides less of the
// scene), the interactive-mode toggle, and the live rotation `live` as q = (x, y, z, w) and as axis and
// angle; wraps before the side panel. The window takes mouse input for the toggle, so a drag that starts
// on the stats text does not look around.
// `at` and `pivot` as ImGui::SetNextWindowPos takes them: the top-left corner, or (compare mode) the
// bottom-left corner just above the lab panel, which leaves the cells' labels at the top free.
// `compact`: without the interactive checkbox (the I key still toggles it), for a low compare column.
void stats_line(WindowState& s, const WindowStats& st, const math::Quat* live, ImVec2 at, ImVec2 pivot,
                float max_width, std::vector<PanelRect>& out, bool compact = false) {
  ImGui::SetNextWindowPos(at, ImGuiCond_Always, pivot);
  const ImGuiWindowFlags flags =
      kAnchored | ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoNav | ImGuiWindowFlags_NoBackground;
  if (ImGui::Begin("stats", nullptr, flags)) {
    const std::string text = stats_text(st);
    const float wrap = std::max(40.0f, max_width - 2 * ImGui::GetStyle().WindowPadding.x);
    shadowed_text(text.c_str(), wrap);
    if (!compact) interactive_toggle(s, wrap);
    if (s.has_skin && compact)
      shadowed_text(
          s.skin_dqs ? "skinning: DQS (dual quaternions)  K: LBS" : "skinning: LBS (linear blend)  K: DQS",
          wrap);
    if (s.has_skin && !compact) skin_switch(s);
    if (s.has_skin && !compact) compare_skin_toggle(s);
    // The rotation drawn this frame (issue 21): the quaternion slerp produced, then its axis and angle.
    if (live) {
      shadowed_text(quat_text(*live).c_str(), wrap);
      // "axis (x, y, z)" and "angle A deg" on one line when both fit, else one under the other: a line
      // never breaks inside a number.
      const std::string aa = axis_angle_text(*live);
      const std::size_t cut = aa.find("  angle");
      shadowed_text(aa.substr(0, cut).c_str(), wrap);
      if (cut != std::string::npos) {
        const std::string angle = aa.substr(cut + 2);
        if (ImGui::GetItemRectSize().x + ImGui::CalcTextSize(angle.c_str()).x + 14 <= wrap)
          ImGui::SameLine(0, 14);
        shadowed_text(angle.c_str(), wrap);
      }
    }
    record_panel(out, "stats");
  }
  ImGui::End();
}

// The timeline strip's controls: play, restart, step, time, speed, path, MSAA, screenshot, help.
void strip_controls(WindowState& s, const anim::Clip& clip) {
  if (ImGui::Button(s.clock.paused() ? "Play" : "Pause", ImVec2(48, 0))) toggle_pause(s);
  flow(button_width("Restart"));
  if (ImGui::Button("Restart")) restart(s);
  flow(2 * ImGui::GetFrameHeight());
  if (ImGui::ArrowButton("##back", ImGuiDir_Left)) {
    s.clock.set_paused(true);
    step(s, -1);
  }
  ImGui::SameLine();
  if (ImGui::ArrowButton("##fwd", ImGuiDir_Right)) {
    s.clock.set_paused(true);
    step(s, +1);
  }
  float t = s.clock.time();
  const float t0 = clip.start_time(), t1 = clip.end_time() > t0 ? clip.end_time() : t0 + 1.0f;
  flow(160);
  ImGui::SetNextItemWidth(std::max(160.0f, ImGui::GetContentRegionAvail().x * 0.25f));
  if (ImGui::SliderFloat("##time", &t, t0, t1, "t = %.2f s")) s.clock.seek(t);
  flow(button_width("1/2x") + button_width("2x") + 100);
  if (ImGui::Button("1/2x")) change_speed(s, 0.5);
  ImGui::SameLine();
  if (ImGui::Button("2x")) change_speed(s, 2.0);
  ImGui::SameLine();
  float speed = static_cast<float>(s.clock.speed());
  ImGui::SetNextItemWidth(92);
  if (ImGui::SliderFloat("##speed", &speed, float(kMinSpeed), float(kMaxSpeed), "speed %.3gx",
                         ImGuiSliderFlags_Logarithmic))
    s.clock.set_speed(speed);
  flow(70);
  ImGui::Checkbox("path", &s.show_path);
  flow(50);
  bool compare = s.compare;
  if (ImGui::Checkbox("lab", &compare)) toggle_compare(s);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("compare interpolation methods side by side (C)");
  flow(70);
  bool msaa = s.msaa > 1;
  if (ImGui::Checkbox("MSAA", &msaa)) s.want_msaa_change = true;
  flow(button_width("F12 shot"));
  if (ImGui::Button("F12 shot")) s.want_screenshot = true;
  flow(button_width("?"));
  if (ImGui::Button("?")) ImGui::OpenPopup("Controls");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Controls (keys and mouse)");
  if (ImGui::BeginPopup("Controls")) {
    ImGui::TextUnformatted(kControlsHelp);
    ImGui::EndPopup();
  }
}

// The slim timeline strip along the bottom edge, full width, with one status line of fixed height: the
// last action's message, or the keyframes' problem when there is none (seen with the panel collapsed).
float timeline_strip(WindowState& s, const LiveKeyframes& keys, std::vector<PanelRect>& out) {
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(ImVec2(0, vp->Size.y), ImGuiCond_Always, ImVec2(0, 1));
  ImGui::SetNextWindowSizeConstraints(ImVec2(vp->Size.x, 0), ImVec2(vp->Size.x, vp->Size.y * 0.5f));
  float height = 0.0f;
  // The background goes behind the controls only (drawn after them, on a channel below): the status
  // line is shadowed text on the scene, so while it is empty it hides nothing (the 20 % budget).
  const ImGuiWindowFlags flags = kAnchored | ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoBackground;
  ImGui::PushStyleVar(ImGuiStyleVar_WindowBorderSize, 0.0f);
  const bool open = ImGui::Begin("timeline", nullptr, flags);
  ImGui::PopStyleVar();
  if (open) {
    ImDrawList* dl = ImGui::GetWindowDrawList();
    dl->ChannelsSplit(2);
    dl->ChannelsSetCurrent(1);
    strip_controls(s, keys.clip());
    const ImVec2 at = ImGui::GetWindowPos();
    const float controls_bottom = ImGui::GetCursorScreenPos().y - ImGui::GetStyle().ItemSpacing.y * 0.5f;
    ImVec4 bg = ImGui::GetStyleColorVec4(ImGuiCol_WindowBg);
    bg.w = 0.6f;
    dl->ChannelsSetCurrent(0);
    dl->AddRectFilled(at, ImVec2(at.x + ImGui::GetWindowWidth(), controls_bottom), ImGui::GetColorU32(bg));
    dl->ChannelsSetCurrent(1);
    const bool problem = s.status.empty() || s.status == keys.error();
    one_line(problem ? keys.error() : s.status, {.color = problem ? &kErrorColor : nullptr, .shadow = true});
    dl->ChannelsMerge();
    height = ImGui::GetWindowSize().y;
    record_panel(out, "timeline");
  }
  ImGui::End();
  return height;
}

// The columns of each display: every display ends with the arc slerp walks to the next key (Ω, with
// "flip" when it took the short way); the quaternion display has q next to the axis and degrees, or in
// their place when the panel is narrower than kWideQuaternionTable; the roll-pitch-yaw display has them
// in place of axis and degrees. fit_columns leaves out what does not fit (640x480).
struct Column {
  const char* name;
};
constexpr float kWideQuaternionTable = 400.0f;  // pixels: room for axis, degrees and q side by side
std::vector<Column> key_columns(RotationDisplay d, float width) {
  switch (d) {
    case RotationDisplay::AxisAngle:
      return {{"t"}, {"translate"}, {"scale"}, {"axis"}, {"deg"}, {"arc"}};
    case RotationDisplay::Quaternion:
      if (width < kWideQuaternionTable) return {{"t"}, {"q (x y z w)"}, {"arc"}};
      return {{"t"}, {"axis"}, {"deg"}, {"q (x y z w)"}, {"arc"}};
    case RotationDisplay::Euler:
      break;
  }
  return {{"t"}, {"translate"}, {"scale"}, {"roll pitch yaw"}, {"arc"}};
}

// The header row; a click on a rotation column's header cycles the display (axis-angle, quaternion,
// roll-pitch-yaw), so the choice costs no row of its own.
void key_headers(WindowState& s, const std::vector<Column>& cols) {
  ImGui::TableNextRow(ImGuiTableRowFlags_Headers);
  for (std::size_t c = 0; c < cols.size(); ++c) {
    ImGui::TableSetColumnIndex(static_cast<int>(c));
    ImGui::TableHeader(cols[c].name);
    const std::string name = cols[c].name;
    if (name == "t" || name == "translate" || name == "scale") continue;
    if (ImGui::IsItemClicked()) s.rotation_display = next_display(s.rotation_display);
    if (!ImGui::IsItemHovered()) continue;
    if (name == "arc")
      ImGui::SetTooltip(
          "the angle slerp turns from this key to the next, 2 acos |q_i . q_i+1| in degrees;\n"
          "flip: their dot product is negative, so slerp goes the short way, to -q_i+1");
    else
      ImGui::SetTooltip("rotations as %s (click: %s)", display_name(s.rotation_display),
                        display_name(next_display(s.rotation_display)));
  }
}

// The text of one cell of row r (key k, arc to the next key when there is one) under the column `name`.
std::string key_cell(const std::string& name, const KeyRow& r, const anim::Keyframe* k, const KeyArc* arc) {
  char text[96] = "";
  if (name == "translate") {
    std::snprintf(text, sizeof text, "%.3g %.3g %.3g", r.translation.x, r.translation.y, r.translation.z);
  } else if (name == "scale") {
    if (r.scale.x == r.scale.y && r.scale.y == r.scale.z)
      std::snprintf(text, sizeof text, "%.3g", r.scale.x);
    else
      std::snprintf(text, sizeof text, "%.3g %.3g %.3g", r.scale.x, r.scale.y, r.scale.z);
  } else if (name == "axis") {
    std::snprintf(text, sizeof text, "%.3g %.3g %.3g", r.axis.x, r.axis.y, r.axis.z);
  } else if (name == "deg") {
    std::snprintf(text, sizeof text, "%.4g", r.degrees);
  } else if (name == "arc") {
    if (arc) return arc_cell(*arc);
  } else if (name == "t") {
    std::snprintf(text, sizeof text, "%.3g", static_cast<double>(r.time));
  } else if (k) {
    const bool euler = name == "roll pitch yaw";
    return rotation_cell(k->rotation, euler ? RotationDisplay::Euler : RotationDisplay::Quaternion);
  }
  return text;
}

// Every cell's text, row by row (cells[i][c] under cols[c]).
using KeyCells = std::vector<std::vector<std::string>>;
KeyCells key_cells(const std::vector<Column>& cols, const std::vector<KeyRow>& rows,
                   std::span<const anim::Keyframe> keys) {
  const bool with_keys = keys.size() == rows.size();
  KeyCells cells(rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const anim::Keyframe* k = with_keys ? &keys[i] : nullptr;
    const bool has_arc = with_keys && i + 1 < keys.size();
    const KeyArc arc = has_arc ? key_arc(keys[i].rotation, keys[i + 1].rotation) : KeyArc{};
    for (const Column& c : cols) cells[i].push_back(key_cell(c.name, rows[i], k, has_arc ? &arc : nullptr));
  }
  return cells;
}

// Leaves out the scale column (the editor shows it) and then the arc column while the widest cells of all the
// columns do not fit in `width` side by side (a narrow window's panel: 220 pixels at its narrowest), so
// that no cell's text is cut off against its neighbour's; the table then sizes each column to its widest
// cell.
void fit_columns(std::vector<Column>& cols, KeyCells& cells, float width) {
  const float pad = 2 * ImGui::GetStyle().CellPadding.x + 1;  // both sides and the border
  std::vector<float> widths(cols.size(), 0.0f);
  for (std::size_t c = 0; c < cols.size(); ++c) {
    widths[c] = ImGui::CalcTextSize("0").x + pad;  // room for a header's first letter
    for (const std::vector<std::string>& row : cells)
      widths[c] = std::max(widths[c], ImGui::CalcTextSize(row[c].c_str()).x + pad);
  }
  for (const std::string drop : {"scale", "arc"}) {
    float total = 0.0f;
    for (float w : widths) total += w;
    const auto it = std::find_if(cols.begin(), cols.end(), [&](const Column& c) { return c.name == drop; });
    if (total <= width || it == cols.end()) continue;
    const auto at = it - cols.begin();
    cols.erase(it);
    widths.erase(widths.begin() + at);
    for (std::vector<std::string>& row : cells) row.erase(row.begin() + at);
  }
}

// The keys as a table; a click selects a row. `keys` are the rows' keyframes (empty when the clip has
// no keyframe view: the quaternion and arc cells stay blank then).
void key_list(WindowState& s, const std::vector<KeyRow>& rows, std::span<const anim::Keyframe> keys) {
  const float avail = ImGui::GetContentRegionAvail().x;
  std::vector<Column> cols = key_columns(s.rotation_display, avail);
  KeyCells cells = key_cells(cols, rows, keys);
  fit_columns(cols, cells, avail);
  // Each column as wide as its widest cell (not its header: "translate" shows as "transla..."), measured
  // every frame; the last one takes what is left.
  const ImGuiTableFlags flags = ImGuiTableFlags_BordersInnerV | ImGuiTableFlags_RowBg |
                                ImGuiTableFlags_ScrollY | ImGuiTableFlags_SizingFixedFit;
  const float height = ImGui::GetTextLineHeightWithSpacing() * (std::min<float>(rows.size(), 5.0f) + 1.3f);
  // The ID names the display and the column count: each column set is a table of its own.
  char id[48];
  std::snprintf(id, sizeof id, "%s##%zu", display_name(s.rotation_display), cols.size());
  if (!ImGui::BeginTable(id, static_cast<int>(cols.size()), flags, ImVec2(0, height))) return;
  ImGui::TableSetupScrollFreeze(0, 1);
  for (std::size_t c = 0; c < cols.size(); ++c)
    ImGui::TableSetupColumn(cols[c].name, ImGuiTableColumnFlags_NoHeaderWidth |
                                              (c + 1 == cols.size() ? ImGuiTableColumnFlags_WidthStretch
                                                                    : ImGuiTableColumnFlags_WidthFixed));
  key_headers(s, cols);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    char label[64];
    std::snprintf(label, sizeof label, "%s##row%zu", cells[i][0].c_str(), i);
    ImGui::TableNextRow();
    ImGui::TableSetColumnIndex(0);
    if (ImGui::Selectable(label, s.selected_key == static_cast<int>(i), ImGuiSelectableFlags_SpanAllColumns))
      s.selected_key = static_cast<int>(i);
    for (std::size_t c = 1; c < cols.size(); ++c) {
      ImGui::TableSetColumnIndex(static_cast<int>(c));
      ImGui::TextUnformatted(cells[i][c].c_str());
    }
  }
  ImGui::EndTable();
}

// The collapsible side panel, anchored to the top-right corner above the timeline strip.
void keyframe_panel(WindowState& s, LiveKeyframes& keys, FileWatcher& watcher, float bottom,
                    const PanelRect* column, std::vector<PanelRect>& out) {
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  // Wider for the quaternion and Euler columns, only while they are shown: the default display keeps the
  // overlay within its 20 % budget (tests/window), these two cover more of the scene when chosen. In
  // compare mode's column, the column's width.
  const bool wide = s.rotation_display != RotationDisplay::AxisAngle;
  // A window narrower than 800 pixels widens its panel to what the file name's line needs (220 pixels
  // cut "skull.json *" at 640x480), up to the 800x600 panel's width: from there up the width is the
  // window's share alone, whatever the file is called (a longer name is cut).
  const float share = wide ? 0.46f : 0.3f;
  const float header = std::min(editor_header_width(keys), 800.0f * share);
  const float widest = wide ? 460.0f : 300.0f;
  const float width =
      column ? column->width - 2 * kMargin : std::clamp(std::max(vp->Size.x * share, header), 220.0f, widest);
  const float right = column ? column->x + column->width : vp->Size.x;
  ImGui::SetNextWindowPos(ImVec2(right - kMargin, kMargin), ImGuiCond_Always, ImVec2(1, 0));
  ImGui::SetNextWindowSizeConstraints(ImVec2(width, 0), ImVec2(width, std::max(40.0f, bottom - 2 * kMargin)));
  ImGui::SetNextWindowCollapsed(false, ImGuiCond_FirstUseEver);
  // Compare mode folds the table away (it would hide a cell) and unfolds it again when it ends.
  if (s.compare_changed) ImGui::SetNextWindowCollapsed(s.compare, ImGuiCond_Always);
  prepare_field_focus(s, keys);  // the script's focus=: unfolded for it
  ImGui::SetNextWindowBgAlpha(0.6f);
  const bool open = ImGui::Begin("Keyframes", nullptr, kAnchored);
  record_panel(out, "keyframes");
  if (!open) {
    ImGui::End();
    return;
  }
  editor_header(s, keys, watcher);  // two lines of fixed height: nothing below moves
  const int n = static_cast<int>(keys.rows().size());
  if (s.selected_key >= n) s.selected_key = n - 1;
  if (s.selected_key < 0) s.selected_key = 0;
  key_list(s, keys.rows(), keys.keys());
  if (s.focus_request) ImGui::SetNextItemOpen(true);
  if (n > 0 && ImGui::CollapsingHeader("edit the selected key")) key_editor(s, keys);
  key_actions(s, keys);
  ImGui::End();
}

}  // namespace

std::vector<PanelRect> draw_panels(WindowState& state, LiveKeyframes& keys, FileWatcher& watcher,
                                   const WindowStats& stats, const LabCurves* lab,
                                   const render::CellRect& column_rect) {
  std::vector<PanelRect> out;
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  const float strip_top = vp->Size.y - timeline_strip(state, keys, out);
  // From the sampler that gives the renderer its world matrix for this time (LiveKeyframes::pose).
  const math::Quat live = keys.pose(state.clock.time()).rotation;
  const bool with_lab = state.compare && lab;
  if (!with_lab) {
    keyframe_panel(state, keys, watcher, strip_top, nullptr, out);
    state.compare_changed = false;
    stats_line(state, stats, &live, ImVec2(kMargin, kMargin), ImVec2(0, 0),
               std::max(120.0f, out.back().x - 3 * kMargin), out);
    return out;
  }
  // Compare mode: the lab at the bottom of the panels' column (compare_layout.h), the stats above it and
  // the folded Keyframes panel at its top; without a column (a small window), at the left over the grid.
  const PanelRect column{"column", float(column_rect.x), float(column_rect.y), float(column_rect.width),
                         float(column_rect.height)};
  const bool col = column.width > 0;
  const float x = col ? column.x + kMargin : kMargin;
  const float width = col ? column.width - 2 * kMargin : std::min(vp->Size.x - 2 * kMargin, 300.0f);
  // Smaller plots in a low window, so that the column holds the lab, the stats and the Keyframes title.
  // From the strip's top, which wraps lower in a narrow window: 1 at 800x600 (strip_top 548).
  const float scale = std::clamp((strip_top - 284.0f) / 264.0f, 0.3f, 1.2f);
  out.push_back(draw_lab_panel(state, *lab, keys.clip(), current_clip_name(keys),
                               ImVec2(x, strip_top - kMargin), width, scale));
  const PanelRect lab_rect = out.back();
  // The live quaternion is slerp's: the lab's numbers stand for all the methods here.
  // Below 100 px over the lab (a 640x480 window, whose strip wraps) the stats leave out the checkbox
  // so that the Keyframes title still fits above them.
  stats_line(state, stats, nullptr, ImVec2(x, lab_rect.y - kMargin), ImVec2(0, 1), width, out,
             lab_rect.y < 100.0f);
  keyframe_panel(state, keys, watcher, out.back().y, col ? &column : nullptr, out);
  state.compare_changed = false;
  return out;
}

}  // namespace qs::app
