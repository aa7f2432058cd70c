#include "app/window/overlay_editor.h"

#include <algorithm>
#include <cstddef>
#include <cstdio>
#include <iterator>

#include <imgui_internal.h>  // GetActiveID: which item a drag or a typed entry belongs to

#include "app/core/bundled_clips.h"
#include "app/core/clip_menu.h"
#include "app/core/key_field.h"
#include "app/core/quat_display.h"

namespace qs::app {

namespace {

const ImVec4 kErrorColor{1.0f, 0.45f, 0.4f, 1.0f};
const ImVec4 kEditedColor{1.0f, 0.85f, 0.4f, 1.0f};  // "edited, not saved"

// The format with the most decimals, from `decimals` down to none, in which every one of the `n`
// values fits its box of the next item (n boxes side by side): a narrow panel (640x480) shows fewer
// decimals rather than cutting a number off ("-7.00" against the next box). Typed entries keep every
// digit; drags move in steps of the decimals shown.
const char* fit_format(const float* v, int n, int decimals = 3) {
  static const char* const kFormats[] = {"%.0f", "%.1f", "%.2f", "%.3f", "%.4f"};
  const ImGuiStyle& st = ImGui::GetStyle();
  const float box =
      (ImGui::CalcItemWidth() - float(n - 1) * st.ItemInnerSpacing.x) / float(n) - 2 * st.FramePadding.x;
  int d = std::clamp(decimals, 0, 4);
  for (; d > 0; --d) {
    bool fits = true;
    for (int i = 0; i < n && fits; ++i) {
      char text[32];
      std::snprintf(text, sizeof text, kFormats[d], static_cast<double>(v[i]));
      fits = ImGui::CalcTextSize(text).x <= box;
    }
    if (fits) break;
  }
  return kFormats[d];
}

// The script's focus= for `w`: the keyboard focus into its component, as a Ctrl+click (a Drag widget
// focused this way becomes its text entry).
void focus_here(WindowState& s, FieldWidget w) {
  if (!s.focus_request || field_spot(s.focus_request->field).widget != w) return;
  ImGui::SetKeyboardFocusHere(field_spot(s.focus_request->field).component);
  s.focus_request.reset();
}

// The selected key's rotation `q` as a quaternion (renormalized after a drag) or as roll-pitch-yaw in
// degrees; a change is written into row `r` as axis + degrees (math::to_axis_angle's w >= 0 form), the
// form the table and the file keep.
bool rotation_editor(WindowState& s, math::Quat q, KeyRow& r) {
  if (s.rotation_display == RotationDisplay::Quaternion) {
    float v[4] = {q.x, q.y, q.z, q.w};
    focus_here(s, FieldWidget::kQuaternion);
    if (!ImGui::DragFloat4("x y z w", v, 0.005f, -1.0f, 1.0f, fit_format(v, 4, 4))) return false;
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

// How the segment from the key on is interpolated, among the keyframe file's three words.
bool interpolation_combo(anim::Interpolation& mode) {
  int index = 0;
  for (std::size_t i = 0; i < anim::kInterpolationWords.size(); ++i)
    if (anim::kInterpolationWords[i].first == mode) index = static_cast<int>(i);
  const char* const items[] = {"linear", "step (hold until the next key)", "cubic (smooth through the keys)"};
  static_assert(std::size(items) == anim::kInterpolationWords.size());
  const bool changed = ImGui::Combo("interp.", &index, items, static_cast<int>(std::size(items)));
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("interpolation from this key to the next");
  if (!changed) return false;
  mode = anim::kInterpolationWords[static_cast<std::size_t>(index)].first;
  return true;
}

// Scale as one number while the lock is ticked (a uniform scale, "scale": 0.25 in the file, stays
// uniform), as x, y, z when it is not; the lock starts ticked for a key whose scale is uniform.
bool scale_editor(WindowState& s, KeyRow& r) {
  if (s.scale_lock_key != s.selected_key) {
    s.scale_lock_key = s.selected_key;
    s.scale_locked = r.scale.x == r.scale.y && r.scale.y == r.scale.z;
  }
  const float inner = ImGui::GetStyle().ItemInnerSpacing.x;
  ImGui::SetNextItemWidth(ImGui::CalcItemWidth() - ImGui::GetFrameHeight() - inner);
  bool changed = false;
  if (s.scale_locked) {
    float u = r.scale.x;
    focus_here(s, FieldWidget::kScale);
    if (ImGui::DragFloat("##scale", &u, 0.01f, 0.001f, 1000.0f)) {
      r.scale = glm::vec3(u);
      changed = true;
    }
  } else {
    focus_here(s, FieldWidget::kScaleXyz);
    changed = ImGui::DragFloat3("##scale", &r.scale.x, 0.01f, 0.001f, 1000.0f, fit_format(&r.scale.x, 3));
  }
  ImGui::SameLine(0, inner);
  ImGui::Checkbox("##uniform", &s.scale_locked);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("uniform scale: one number for x, y and z (untick to edit them apart)");
  ImGui::SameLine(0, inner);
  ImGui::TextUnformatted("scale");
  return changed;
}

// Drops `s`'s last UTF-8 character: its continuation bytes (10xxxxxx) and the byte that leads them (a
// lone lead byte before "..." would take the first dot with it and show as a stray glyph).
void pop_character(std::string& s) {
  while (!s.empty() && (static_cast<unsigned char>(s.back()) & 0xC0) == 0x80) s.pop_back();
  if (!s.empty()) s.pop_back();
}

// A combo's width beside its preview text: the padding before the text and the arrow (ImGui clips the
// preview at the arrow).
float combo_chrome() {
  return ImGui::GetStyle().FramePadding.x + ImGui::GetFrameHeight();
}

// The Clips menu: the file playing as its preview (a star while it has unsaved edits), the bundled
// demonstration clips (core/bundled_clips.h) as its items, opened by clip_menu.h (asking first over
// unsaved edits); `reserve`: pixels left at the line's right end.
void clips_combo(WindowState& s, const LiveKeyframes& keys, const FileWatcher& watcher, float reserve) {
  const std::string current = current_clip_name(keys);
  const float width = std::max(40.0f, ImGui::GetContentRegionAvail().x - reserve);
  const std::string preview =
      fit_file_name(keys.path().filename().string(), keys.dirty() ? " *" : "", width - combo_chrome());
  ImGui::SetNextItemWidth(width);
  if (ImGui::BeginCombo("##clips", preview.c_str())) {
    ImGui::TextDisabled("bundled clips (N: the next one)");
    for (const BundledClip& c : bundled_clips()) {
      if (ImGui::Selectable(c.name, current == c.name)) s.want_clip = c.name;
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", c.what);
    }
    ImGui::EndCombo();
  }
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("watching %s\nclick: the bundled demonstration clips (N: the next one)",
                      watcher.path().c_str());
}

// The gesture an edit belongs to: a new one whenever no item was active or another one became active.
std::uint64_t gesture(WindowState& s) {
  const ImGuiID active = ImGui::GetActiveID();
  if (active == 0 || active != s.edit_active_id) ++s.edit_gesture;
  s.edit_active_id = active;
  return s.edit_gesture;
}

}  // namespace

void one_line(const std::string& text, const LineStyle& style) {
  std::string line = text.substr(0, text.find('\n'));
  bool clipped = line.size() < text.size();
  const float avail = ImGui::GetContentRegionAvail().x - style.reserve;
  if (ImGui::CalcTextSize(line.c_str()).x > avail) {
    clipped = true;
    while (!line.empty() && ImGui::CalcTextSize((line + "...").c_str()).x > avail) line.pop_back();
    line += "...";
  }
  if (style.frame_height) ImGui::AlignTextToFramePadding();
  if (style.shadow) {
    const ImVec2 at = ImGui::GetCursorScreenPos();
    ImGui::GetWindowDrawList()->AddText(ImVec2(at.x + 1, at.y + 1), IM_COL32(0, 0, 0, 200), line.c_str());
  }
  if (style.color) ImGui::PushStyleColor(ImGuiCol_Text, *style.color);
  ImGui::TextUnformatted(line.empty() ? " " : line.c_str());
  if (style.color) ImGui::PopStyleColor();
  if (clipped && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", text.c_str());
}

void flow(float width) {
  const float right = ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x;
  if (ImGui::GetItemRectMax().x + ImGui::GetStyle().ItemSpacing.x + width <= right) ImGui::SameLine();
}

float button_width(const char* label) {
  return ImGui::CalcTextSize(label, nullptr, true).x + 2 * ImGui::GetStyle().FramePadding.x;
}

void prepare_field_focus(WindowState& s, const LiveKeyframes& keys) {
  if (!s.focus_request) return;
  const FieldRequest f = *s.focus_request;
  if (f.key < 0 || static_cast<std::size_t>(f.key) >= keys.rows().size()) {
    s.status = "focus: there is no key " + std::to_string(f.key);
    s.focus_request.reset();
    return;
  }
  s.selected_key = f.key;
  const FieldWidget w = field_spot(f.field).widget;
  if (w == FieldWidget::kQuaternion) s.rotation_display = RotationDisplay::Quaternion;
  if (w == FieldWidget::kAxis || w == FieldWidget::kDegrees) s.rotation_display = RotationDisplay::AxisAngle;
  if (w == FieldWidget::kScale || w == FieldWidget::kScaleXyz) {
    s.scale_lock_key = f.key;
    s.scale_locked = w == FieldWidget::kScale;
  }
  ImGui::SetNextWindowCollapsed(false, ImGuiCond_Always);
}

std::string fit_file_name(std::string name, const std::string& star, float room) {
  if (ImGui::CalcTextSize((name + star).c_str()).x <= room) return name + star;
  const std::string cut = "..." + star;
  while (!name.empty() && ImGui::CalcTextSize((name + cut).c_str()).x > room) pop_character(name);
  return name + cut;
}

float editor_header_width(const LiveKeyframes& keys) {
  const ImGuiStyle& st = ImGui::GetStyle();
  const std::string preview = keys.path().filename().string() + " *";  // the star's room kept: no jump
  const float loop = ImGui::GetFrameHeight() + st.ItemInnerSpacing.x + ImGui::CalcTextSize("loop").x;
  const float combo = ImGui::CalcTextSize(preview.c_str()).x + combo_chrome();
  return 2 * st.WindowPadding.x + loop + st.ItemSpacing.x + combo + st.ItemSpacing.x + button_width("Revert");
}

void editor_header(WindowState& s, LiveKeyframes& keys, const FileWatcher& watcher) {
  bool loop = keys.loop();
  if (ImGui::Checkbox("loop", &loop)) keys.set_loop(loop);
  ImGui::SameLine();
  const float revert = button_width("Revert");
  clips_combo(s, keys, watcher, revert + ImGui::GetStyle().ItemSpacing.x);
  // At the line's right end, where it takes no row of its own.
  ImGui::SameLine(ImGui::GetWindowContentRegionMax().x - revert);
  ImGui::BeginDisabled(!keys.dirty());
  if (ImGui::Button("Revert")) {
    s.want_reload = true;  // a reload: one undo step, Ctrl+Z brings the edits back
    s.disk_conflict = false;
  }
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
    ImGui::SetTooltip("back to %s as it is on disk (Ctrl+Z undoes it)", keys.path().c_str());
  ImGui::EndDisabled();
  if (!s.disk_conflict) {
    // The second line: the problem, else the unsaved state in words (short enough for the panel at its
    // narrowest, 220 pixels), else blank.
    if (!keys.error().empty())
      one_line(keys.error(), {.color = &kErrorColor, .frame_height = true});
    else
      one_line(keys.dirty() ? "edited, not saved (Ctrl+S)" : "",
               {.color = &kEditedColor, .frame_height = true});
    return;
  }
  ImGui::AlignTextToFramePadding();
  ImGui::TextColored(kErrorColor, "changed on disk:");
  ImGui::SameLine();
  if (ImGui::Button("Reload")) s.want_reload = true;
  ImGui::SameLine();
  if (ImGui::Button("Keep mine")) {
    s.disk_conflict = false;
    s.status = "kept your edits; Save writes them over the file on disk";
  }
}

void key_editor(WindowState& s, LiveKeyframes& keys) {
  const std::size_t i = static_cast<std::size_t>(s.selected_key);
  KeyRow r = keys.rows()[i];
  const std::uint64_t g = gesture(s);
  bool changed = false;
  ImGui::PushItemWidth(-80);
  focus_here(s, FieldWidget::kTime);
  changed |= ImGui::DragFloat("time", &r.time, 0.01f, 0.0f, 0.0f, "%.3f s");
  focus_here(s, FieldWidget::kTranslation);
  changed |=
      ImGui::DragFloat3("translation", &r.translation.x, 0.05f, 0.0f, 0.0f, fit_format(&r.translation.x, 3));
  changed |= scale_editor(s, r);
  if (s.rotation_display == RotationDisplay::AxisAngle || keys.keys().size() != keys.rows().size()) {
    focus_here(s, FieldWidget::kAxis);
    changed |= ImGui::DragFloat3("axis", &r.axis.x, 0.01f, 0.0f, 0.0f, fit_format(&r.axis.x, 3));
    focus_here(s, FieldWidget::kDegrees);
    changed |= ImGui::DragFloat("degrees", &r.degrees, 0.5f, -720.0f, 720.0f, "%.1f");
  } else {
    changed |= rotation_editor(s, keys.keys()[i].rotation, r);
  }
  changed |= interpolation_combo(r.interpolation);
  ImGui::PopItemWidth();
  if (changed) keys.edit(i, r, g);
  // Esc left a typed entry: the key as it was before it, not as ImGui printed it back.
  const bool left = s.edit_active_id != 0 && ImGui::GetActiveID() == 0;
  if (left && ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape), false)) keys.cancel_gesture(g);
}

void key_actions(WindowState& s, LiveKeyframes& keys) {
  if (ImGui::Button("Add after")) {
    keys.add_after(static_cast<std::size_t>(s.selected_key));
    if (keys.rows().size() > 1) ++s.selected_key;
  }
  flow(button_width("Delete"));
  if (ImGui::Button("Delete") && !keys.rows().empty()) keys.remove(static_cast<std::size_t>(s.selected_key));
  const float save_width = button_width("Save*");  // the same width with and without the star
  flow(save_width);
  ImGui::BeginDisabled(!keys.dirty());
  if (ImGui::Button(keys.dirty() ? "Save*###save" : "Save###save", ImVec2(save_width, 0))) s.want_save = true;
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
    ImGui::SetTooltip("writes %s%s (Ctrl+S)", keys.save_path().c_str(),
                      keys.save_path() != keys.path() ? " (a copy of the bundled file)" : "");
  ImGui::EndDisabled();
}

}  // namespace qs::app
