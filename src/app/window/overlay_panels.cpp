#include "app/window/overlay_panels.h"

#include <algorithm>
#include <cstdio>
#include <span>
#include <string>

#include <imgui.h>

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
    "K           a skinned model: linear blend / dual-quaternion skinning\n"
    "Tab         show / hide the overlay\n"
    "Esc         quit";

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

// SameLine() when an item `width` pixels wide still fits on the current row, so rows wrap at any size.
void flow(float width) {
  const float right = ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x;
  if (ImGui::GetItemRectMax().x + ImGui::GetStyle().ItemSpacing.x + width <= right) ImGui::SameLine();
}

float button_width(const char* label) {
  return ImGui::CalcTextSize(label, nullptr, true).x + 2 * ImGui::GetStyle().FramePadding.x;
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

// One line of stats at the top left, as shadowed text without a panel behind it (it hides less of the
// scene), the interactive-mode toggle, and the live rotation `live` as q = (x, y, z, w) and as axis and
// angle; wraps before the side panel. The window takes mouse input for the toggle, so a drag that starts
// on the stats text does not look around.
// `at` and `pivot` as ImGui::SetNextWindowPos takes them: the top-left corner, or (compare mode) the
// bottom-left corner just above the lab panel, which leaves the cells' labels at the top free.
void stats_line(WindowState& s, const WindowStats& st, math::Quat live, ImVec2 at, ImVec2 pivot,
                float max_width, std::vector<PanelRect>& out) {
  ImGui::SetNextWindowPos(at, ImGuiCond_Always, pivot);
  const ImGuiWindowFlags flags =
      kAnchored | ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoNav | ImGuiWindowFlags_NoBackground;
  if (ImGui::Begin("stats", nullptr, flags)) {
    char text[160];
    std::snprintf(text, sizeof text, "%.1f fps  %.1f ms (CPU %.2f ms)  %ux%u %s  MSAA %ux  %llu frames",
                  st.fps, st.frame_ms, st.cpu_ms, st.width, st.height, st.present_mode.c_str(), st.msaa,
                  static_cast<unsigned long long>(st.frames));
    const float wrap = std::max(40.0f, max_width - 2 * ImGui::GetStyle().WindowPadding.x);
    shadowed_text(text, wrap);
    interactive_toggle(s, wrap);
    if (s.has_skin)
      shadowed_text(
          s.skin_dqs ? "skinning: DQS (dual quaternions)  K: LBS" : "skinning: LBS (linear blend)  K: DQS",
          wrap);
    // The rotation drawn this frame (issue 21): the quaternion slerp produced, then its axis and angle.
    shadowed_text(quat_text(live).c_str(), wrap);
    shadowed_text(axis_angle_text(live).c_str(), wrap);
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

// The slim timeline strip along the bottom edge, full width; its status and error lines wrap.
float timeline_strip(WindowState& s, const LiveKeyframes& keys, std::vector<PanelRect>& out) {
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(ImVec2(0, vp->Size.y), ImGuiCond_Always, ImVec2(0, 1));
  ImGui::SetNextWindowSizeConstraints(ImVec2(vp->Size.x, 0), ImVec2(vp->Size.x, vp->Size.y * 0.5f));
  ImGui::SetNextWindowBgAlpha(0.6f);
  float height = 0.0f;
  const ImGuiWindowFlags flags = kAnchored | ImGuiWindowFlags_NoTitleBar;
  if (ImGui::Begin("timeline", nullptr, flags)) {
    strip_controls(s, keys.clip());
    if (!s.status.empty()) ImGui::TextWrapped("%s", s.status.c_str());
    if (!keys.error().empty()) {
      // Also here, so the problem is seen even with the keyframes panel collapsed.
      ImGui::PushStyleColor(ImGuiCol_Text, kErrorColor);
      ImGui::TextWrapped("%s", keys.error().c_str());
      ImGui::PopStyleColor();
    }
    height = ImGui::GetWindowSize().y;
    record_panel(out, "timeline");
  }
  ImGui::End();
  return height;
}

// The columns of each display (name, stretch weight): axis-angle's are the table as it always was (no
// room for more in the 20 % budget); the quaternion display has q next to the axis and degrees, the
// roll-pitch-yaw display has them in place of axis and degrees, and both end with the arc to the next key
// (the panel is wider then).
struct Column {
  const char* name;
  float weight;
};
std::vector<Column> key_columns(RotationDisplay d) {
  switch (d) {
    case RotationDisplay::AxisAngle:
      return {{"t", 0.5f}, {"translate", 1.9f}, {"scale", 1.0f}, {"axis", 1.2f}, {"deg", 0.8f}};
    case RotationDisplay::Quaternion:
      return {{"t", 0.4f}, {"axis", 1.0f}, {"deg", 0.8f}, {"q (x y z w)", 4.6f}, {"arc", 1.8f}};
    case RotationDisplay::Euler:
      break;
  }
  return {{"t", 0.4f}, {"translate", 1.7f}, {"scale", 0.9f}, {"roll pitch yaw", 2.6f}, {"arc", 1.6f}};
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

// One cell of row r (key k, arc to the next key when there is one) under the column `name`.
void key_cell(const std::string& name, const KeyRow& r, const anim::Keyframe* k, const KeyArc* arc) {
  if (name == "translate") {
    ImGui::Text("%.3g %.3g %.3g", r.translation.x, r.translation.y, r.translation.z);
  } else if (name == "scale") {
    if (r.scale.x == r.scale.y && r.scale.y == r.scale.z)
      ImGui::Text("%.3g", r.scale.x);
    else
      ImGui::Text("%.3g %.3g %.3g", r.scale.x, r.scale.y, r.scale.z);
  } else if (name == "axis") {
    ImGui::Text("%.3g %.3g %.3g", r.axis.x, r.axis.y, r.axis.z);
  } else if (name == "deg") {
    ImGui::Text("%.4g", r.degrees);
  } else if (name == "arc") {
    if (arc) ImGui::TextUnformatted(arc_cell(*arc).c_str());
  } else if (k) {
    const bool euler = name == "roll pitch yaw";
    ImGui::TextUnformatted(
        rotation_cell(k->rotation, euler ? RotationDisplay::Euler : RotationDisplay::Quaternion).c_str());
  }
}

// The keys as a table; a click selects a row. `keys` are the rows' keyframes (empty when the clip has
// no keyframe view: the quaternion and arc cells stay blank then).
void key_list(WindowState& s, const std::vector<KeyRow>& rows, std::span<const anim::Keyframe> keys) {
  const std::vector<Column> cols = key_columns(s.rotation_display);
  const ImGuiTableFlags flags = ImGuiTableFlags_BordersInnerV | ImGuiTableFlags_RowBg |
                                ImGuiTableFlags_ScrollY | ImGuiTableFlags_SizingStretchProp;
  const float height = ImGui::GetTextLineHeightWithSpacing() * (std::min<float>(rows.size(), 5.0f) + 1.3f);
  // The ID names the display: each column set keeps its own widths.
  const char* id = display_name(s.rotation_display);
  if (!ImGui::BeginTable(id, static_cast<int>(cols.size()), flags, ImVec2(0, height))) return;
  ImGui::TableSetupScrollFreeze(0, 1);
  for (const Column& c : cols) ImGui::TableSetupColumn(c.name, ImGuiTableColumnFlags_None, c.weight);
  key_headers(s, cols);
  const bool with_keys = keys.size() == rows.size();
  for (std::size_t i = 0; i < rows.size(); ++i) {
    char label[64];
    std::snprintf(label, sizeof label, "%.3g##row%zu", static_cast<double>(rows[i].time), i);
    ImGui::TableNextRow();
    ImGui::TableSetColumnIndex(0);
    if (ImGui::Selectable(label, s.selected_key == static_cast<int>(i), ImGuiSelectableFlags_SpanAllColumns))
      s.selected_key = static_cast<int>(i);
    const anim::Keyframe* k = with_keys ? &keys[i] : nullptr;
    KeyArc arc;
    if (with_keys && i + 1 < keys.size()) arc = key_arc(keys[i].rotation, keys[i + 1].rotation);
    for (std::size_t c = 1; c < cols.size(); ++c) {
      ImGui::TableSetColumnIndex(static_cast<int>(c));
      key_cell(cols[c].name, rows[i], k, with_keys && i + 1 < keys.size() ? &arc : nullptr);
    }
  }
  ImGui::EndTable();
}

// The selected key's rotation `q` as a quaternion (renormalized after a drag) or as roll-pitch-yaw in
// degrees; a change is written into row `r` as axis + degrees (math::to_axis_angle's w >= 0 form), the
// form the table and the file keep.
bool rotation_editor(RotationDisplay d, math::Quat q, KeyRow& r) {
  if (d == RotationDisplay::Quaternion) {
    float v[4] = {q.x, q.y, q.z, q.w};
    if (!ImGui::DragFloat4("x y z w", v, 0.005f, -1.0f, 1.0f, "%.4f")) return false;
    q = {v[0], v[1], v[2], v[3]};
    if (!(math::norm(q) > 1e-6f)) return false;
    q = math::normalize(q);
  } else {
    const RollPitchYaw e = roll_pitch_yaw(q);
    float v[3] = {e.roll, e.pitch, e.yaw};
    if (!ImGui::DragFloat3("roll pitch yaw", v, 0.5f, -180.0f, 180.0f, "%.1f")) return false;
    q = from_roll_pitch_yaw({v[0], v[1], v[2]});
  }
  const AxisDegrees a = axis_degrees(q);
  r.axis = a.axis;
  r.degrees = a.degrees;
  return true;
}

// The selected key's fields; a change goes through LiveKeyframes::edit.
void key_editor(const WindowState& s, LiveKeyframes& keys) {
  const std::size_t i = static_cast<std::size_t>(s.selected_key);
  KeyRow r = keys.rows()[i];
  bool changed = false;
  ImGui::PushItemWidth(-80);
  changed |= ImGui::DragFloat("time", &r.time, 0.01f, 0.0f, 0.0f, "%.3f s");
  changed |= ImGui::DragFloat3("translation", &r.translation.x, 0.05f);
  changed |= ImGui::DragFloat3("scale", &r.scale.x, 0.01f, 0.001f, 1000.0f);
  if (s.rotation_display == RotationDisplay::AxisAngle || keys.keys().size() != keys.rows().size()) {
    changed |= ImGui::DragFloat3("axis", &r.axis.x, 0.01f);
    changed |= ImGui::DragFloat("degrees", &r.degrees, 0.5f, -720.0f, 720.0f, "%.1f");
  } else {
    changed |= rotation_editor(s.rotation_display, keys.keys()[i].rotation, r);
  }
  changed |= ImGui::Checkbox("step (hold until the next key)", &r.step);
  ImGui::PopItemWidth();
  if (changed) keys.edit(i, r);
}

// Add after / Delete / Save (disabled while nothing changed); the row wraps.
void key_actions(WindowState& s, LiveKeyframes& keys, FileWatcher& watcher) {
  if (ImGui::Button("Add after")) {
    keys.add_after(static_cast<std::size_t>(s.selected_key));
    if (keys.rows().size() > 1) ++s.selected_key;
  }
  flow(button_width("Delete"));
  if (ImGui::Button("Delete") && !keys.rows().empty()) keys.remove(static_cast<std::size_t>(s.selected_key));
  flow(button_width("Save*"));
  ImGui::BeginDisabled(!keys.dirty());
  if (ImGui::Button(keys.dirty() ? "Save*" : "Save")) {
    const bool copy = keys.save_path() != keys.path();
    if (keys.save()) {
      if (watcher.path() == keys.path()) watcher.rebaseline();  // our own write is not a reload
      s.status = "saved " + keys.path().string();
      if (copy)
        s.status +=
            " (a copy: the bundled file is never rewritten; it is watched from now on, and "
            "--keyframes " +
            keys.path().string() + " opens it next time)";
    }
  }
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
    ImGui::SetTooltip("writes %s%s", keys.save_path().c_str(),
                      keys.save_path() != keys.path() ? " (a copy of the bundled file)" : "");
  ImGui::EndDisabled();
}

// The collapsible side panel, anchored to the top-right corner above the timeline strip.
void keyframe_panel(WindowState& s, LiveKeyframes& keys, FileWatcher& watcher, float bottom,
                    std::vector<PanelRect>& out) {
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  // Wider for the quaternion and Euler columns, only while they are shown: the default display keeps the
  // overlay within its 20 % budget (tests/window), these two cover more of the scene when chosen.
  const bool wide = s.rotation_display != RotationDisplay::AxisAngle;
  const float width = std::clamp(vp->Size.x * (wide ? 0.46f : 0.3f), 150.0f, wide ? 460.0f : 300.0f);
  ImGui::SetNextWindowPos(ImVec2(vp->Size.x - kMargin, kMargin), ImGuiCond_Always, ImVec2(1, 0));
  ImGui::SetNextWindowSizeConstraints(ImVec2(width, 0), ImVec2(width, std::max(40.0f, bottom - 2 * kMargin)));
  ImGui::SetNextWindowCollapsed(false, ImGuiCond_FirstUseEver);
  // Compare mode folds the table away (it would hide a cell) and unfolds it again when it ends.
  if (s.compare_changed) ImGui::SetNextWindowCollapsed(s.compare, ImGuiCond_Always);
  ImGui::SetNextWindowBgAlpha(0.6f);
  const bool open = ImGui::Begin("Keyframes", nullptr, kAnchored);
  record_panel(out, "keyframes");
  if (!open) {
    ImGui::End();
    return;
  }
  ImGui::PushTextWrapPos(0.0f);
  bool loop = keys.loop();
  if (ImGui::Checkbox("loop", &loop)) keys.set_loop(loop);
  ImGui::SameLine();
  ImGui::Text("%s%s", keys.path().filename().c_str(), keys.dirty() ? "  (edited, not saved)" : "");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("watching %s", keys.path().c_str());
  if (!keys.error().empty()) ImGui::TextColored(kErrorColor, "%s", keys.error().c_str());
  if (s.disk_conflict) {
    ImGui::TextColored(kErrorColor, "file changed on disk");
    if (ImGui::Button("Reload")) s.want_reload = true;
    ImGui::SameLine();
    if (ImGui::Button("Keep mine")) {
      s.disk_conflict = false;
      s.status = "kept your edits; Save writes them over the file on disk";
    }
  }
  ImGui::PopTextWrapPos();
  const int n = static_cast<int>(keys.rows().size());
  if (s.selected_key >= n) s.selected_key = n - 1;
  if (s.selected_key < 0) s.selected_key = 0;
  key_list(s, keys.rows(), keys.keys());
  if (n > 0 && ImGui::CollapsingHeader("edit the selected key")) key_editor(s, keys);
  key_actions(s, keys, watcher);
  ImGui::End();
}

}  // namespace

std::vector<PanelRect> draw_panels(WindowState& state, LiveKeyframes& keys, FileWatcher& watcher,
                                   const WindowStats& stats, const LabCurves* lab, bool lab_at_right) {
  std::vector<PanelRect> out;
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  const float strip = timeline_strip(state, keys, out);
  const bool with_lab = state.compare && lab;
  if (with_lab) out.push_back(draw_lab_panel(state, *lab, keys.clip(), vp->Size.y - strip, lab_at_right));
  const PanelRect lab_rect = with_lab ? out.back() : PanelRect{};
  // The side panel ends above the lab panel when that shares the right edge.
  keyframe_panel(state, keys, watcher, with_lab && lab_at_right ? lab_rect.y : vp->Size.y - strip, out);
  state.compare_changed = false;
  // From the sampler that gives the renderer its world matrix for this time (LiveKeyframes::pose).
  const math::Quat live = keys.pose(state.clock.time()).rotation;
  const float panel_left = out.back().x;
  if (!with_lab)
    stats_line(state, stats, live, ImVec2(kMargin, kMargin), ImVec2(0, 0),
               std::max(120.0f, panel_left - 3 * kMargin), out);
  else
    stats_line(state, stats, live, ImVec2(lab_rect.x, lab_rect.y - kMargin), ImVec2(0, 1),
               std::max(120.0f, lab_at_right ? lab_rect.width : panel_left - lab_rect.x - 2 * kMargin), out);
  return out;
}

}  // namespace qs::app
