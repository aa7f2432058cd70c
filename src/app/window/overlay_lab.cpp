// The interpolation lab's panel and cell labels (see overlay_lab.h), drawn with ImGui's draw lists.
#include "app/window/overlay_lab.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <string>

#include <imgui.h>

#include "app/core/bundled_clips.h"

namespace qs::app {

namespace {

constexpr ImGuiWindowFlags kAnchored = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
                                       ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_AlwaysAutoResize |
                                       ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoTitleBar;
// The |ω(t)| plot fills the panel's width, kPlotAspect times as high; the forward-axis inset is a square
// of half the width within these bounds (126 px at 800x600), the current |ω| numbers beside it; both
// times the panel's height scale (draw_lab_panel).
constexpr float kPlotAspect = 0.36f, kMinSphere = 80.0f, kMaxSphere = 170.0f;
constexpr float kAxisGutter = 30.0f;  // left of the plot: the |ω| tick labels
constexpr float kDotSpacing = 0.5f;   // seconds between the equal-time rings on each sphere path
// The inset's fixed view of the sphere: yawed and pitched so that paths near the poles and the
// equator both stay visible (a view straight down +z would fold the front and back halves together).
constexpr float kSphereYaw = 0.6f, kSpherePitch = 0.45f;  // radians
const ImU32 kPlotBackground = IM_COL32(10, 10, 14, 200);
const ImU32 kGrid = IM_COL32(255, 255, 255, 40);
const ImU32 kTimeMarker = IM_COL32(255, 255, 255, 220);
const ImU32 kHoverMarker = IM_COL32(255, 230, 120, 160);
const ImU32 kKeyLine = IM_COL32(255, 255, 255, 70);
const ImU32 kTickText = IM_COL32(255, 255, 255, 170);

ImU32 colour(anim::Method m, int alpha = 255) {
  const render::Rgba c = render::method_colour(m);
  return IM_COL32(c[0], c[1], c[2], alpha);
}

// The six checkboxes, three per row, each in its method's colour.
void method_checkboxes(WindowState& s) {
  for (std::size_t i = 0; i < anim::kAllMethods.size(); ++i) {
    const anim::Method m = anim::kAllMethods[i];
    if (i % 3 != 0) ImGui::SameLine(ImGui::GetStyle().WindowPadding.x + static_cast<float>(i % 3) * 80.0f);
    bool on = compare_method_selected(s, m);
    ImGui::PushStyleColor(ImGuiCol_CheckMark, ImGui::ColorConvertU32ToFloat4(colour(m)));
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::ColorConvertU32ToFloat4(colour(m)));
    if (ImGui::Checkbox(anim::method_name(m), &on)) set_compare_method(s, m, on);
    ImGui::PopStyleColor(2);
  }
}

// The Clips menu: the bundled demonstration clips (core/bundled_clips.h), opened by clip_menu.h.
void clip_combo(WindowState& s, const std::string& current) {
  ImGui::SetNextItemWidth(120);
  if (ImGui::BeginCombo("clip", current.empty() ? "(own file)" : current.c_str())) {
    for (const BundledClip& c : bundled_clips()) {
      if (ImGui::Selectable(c.name, current == c.name)) s.want_clip = c.name;
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", c.what);
    }
    ImGui::EndCombo();
  }
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("bundled demonstration clips (assets/animations)");
}

// Where the speed plot is on screen: time along x, |ω| up, both from zero.
struct PlotFrame {
  ImVec2 p0, p1;  // the plotting area
  float t0 = 0, span = 1, top = 1;
  float x_of(float t) const { return p0.x + (t - t0) / span * (p1.x - p0.x); }
  float y_of(float w) const { return p1.y - std::clamp(w / top, 0.0f, 1.0f) * (p1.y - p0.y); }
  float t_at(float x) const { return t0 + std::clamp((x - p0.x) / (p1.x - p0.x), 0.0f, 1.0f) * span; }
};

// Tick labels: |ω| on the left of the plot, seconds under it, with faint grid lines.
void plot_axes(ImDrawList* dl, const PlotFrame& f) {
  char text[16];
  const float dy = tick_step(f.top, 4);
  for (float w = 0.0f; w <= f.top * 1.0001f; w += dy) {
    const float y = f.y_of(w);
    dl->AddLine(ImVec2(f.p0.x, y), ImVec2(f.p1.x, y), kGrid);
    std::snprintf(text, sizeof text, "%.3g", static_cast<double>(w));
    const ImVec2 sz = ImGui::CalcTextSize(text);
    dl->AddText(ImVec2(f.p0.x - sz.x - 3, y - sz.y / 2), kTickText, text);
  }
  const float dt = tick_step(f.span, std::max(2, static_cast<int>((f.p1.x - f.p0.x) / 40.0f)));
  for (float t = std::ceil(f.t0 / dt) * dt; t <= f.t0 + f.span * 1.0001f; t += dt) {
    const float x = f.x_of(t);
    dl->AddLine(ImVec2(x, f.p1.y), ImVec2(x, f.p1.y + 3), kTickText);
    std::snprintf(text, sizeof text, "%.3g", static_cast<double>(t));
    const ImVec2 sz = ImGui::CalcTextSize(text);
    dl->AddText(ImVec2(std::min(x - sz.x / 2, f.p1.x - sz.x), f.p1.y + 3), kTickText, text);
  }
}

// Under the pointer: a line at its time and each method's |ω| there; a click seeks the clock to it.
void plot_hover(WindowState& s, const anim::Clip& clip, const PlotFrame& f, ImDrawList* dl) {
  if (!ImGui::IsItemHovered()) return;
  const float t = f.t_at(ImGui::GetIO().MousePos.x);
  dl->AddLine(ImVec2(f.x_of(t), f.p0.y), ImVec2(f.x_of(t), f.p1.y), kHoverMarker);
  if (ImGui::IsItemClicked()) s.clock.seek(t);
  ImGui::BeginTooltip();
  ImGui::Text("t = %.2f s (click: go there)", static_cast<double>(t));
  for (anim::Method m : s.compare_methods)
    ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(colour(m)), "%-6s %6.3f rad/s", anim::method_name(m),
                       static_cast<double>(anim::angular_speed(clip, m, t)));
  ImGui::EndTooltip();
}

// |ω(t)| of every selected method over the clip, with tick values; the current time as a white line,
// the key times as grey ones; a caption under it says what it shows.
void speed_plot(WindowState& s, const LabCurves& curves, const anim::Clip& clip, float width, float scale) {
  const ImVec2 at = ImGui::GetCursorScreenPos();
  const float height = std::round(width * kPlotAspect * scale), line = ImGui::GetTextLineHeight();
  ImGui::InvisibleButton("##speed", ImVec2(width, height + line + 4));
  ImDrawList* dl = ImGui::GetWindowDrawList();
  PlotFrame f{ImVec2(at.x + kAxisGutter, at.y + line / 2), ImVec2(at.x + width - 4, at.y + height)};
  f.t0 = curves.times.front();
  f.span = curves.times.back() > f.t0 ? curves.times.back() - f.t0 : 1.0f;
  f.top = speed_plot_top(curves, s.compare_methods);
  dl->AddRectFilled(f.p0, f.p1, kPlotBackground);
  plot_axes(dl, f);
  for (float k : clip.times()) dl->AddLine(ImVec2(f.x_of(k), f.p0.y), ImVec2(f.x_of(k), f.p1.y), kKeyLine);
  std::vector<ImVec2> pts(curves.times.size());
  for (anim::Method m : s.compare_methods) {
    const LabCurve& c = curves.of(m);
    for (std::size_t i = 0; i < pts.size(); ++i) pts[i] = ImVec2(f.x_of(curves.times[i]), f.y_of(c.speed[i]));
    dl->AddPolyline(pts.data(), static_cast<int>(pts.size()), colour(m), 0, 2.0f);
  }
  const float now = s.clock.time();
  dl->AddLine(ImVec2(f.x_of(now), f.p0.y), ImVec2(f.x_of(now), f.p1.y), kTimeMarker, 1.0f);
  plot_hover(s, clip, f, dl);
  ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + width);
  ImGui::TextDisabled("angular speed |w| of each method (rad/s) against time (s)");
  ImGui::PopTextWrapPos();
}

// The forward axis on the unit sphere, orthographic; the far hemisphere's part of a path is faint.
struct SphereView {
  ImVec2 centre;
  float radius;
  // Screen point and whether it faces the viewer (book axes: +z away from the viewer).
  ImVec2 project(glm::vec3 p, bool& front) const {
    const float cy = std::cos(kSphereYaw), sy = std::sin(kSphereYaw);
    const glm::vec3 a(cy * p.x - sy * p.z, p.y, sy * p.x + cy * p.z);
    const float cp = std::cos(kSpherePitch), sp = std::sin(kSpherePitch);
    const glm::vec3 b(a.x, cp * a.y - sp * a.z, sp * a.y + cp * a.z);
    front = b.z <= 0.0f;
    return ImVec2(centre.x + radius * b.x, centre.y - radius * b.y);
  }
};

// One method's path with a ring every kDotSpacing seconds: equal time apart, so where two methods share
// a path (slerp and nlerp) their rings still show their different pace. Rings are larger for methods
// later in the selection, so that coinciding ones stay visible.
void sphere_path(ImDrawList* dl, const SphereView& view, const LabCurves& curves, anim::Method m,
                 float ring) {
  const LabCurve& c = curves.of(m);
  const float dt = curves.times.size() > 1 ? curves.times[1] - curves.times[0] : 1.0f;
  const std::size_t every = std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(kDotSpacing / dt)));
  for (std::size_t i = 0; i < c.forward.size(); ++i) {
    bool fa = false, fb = false;
    const ImVec2 b = view.project(c.forward[i], fb);
    if (i > 0) {
      const ImVec2 a = view.project(c.forward[i - 1], fa);
      dl->AddLine(a, b, colour(m, fa && fb ? 230 : 60), 1.2f);
    }
    if (i % every == 0) dl->AddCircle(b, ring, colour(m, fb ? 255 : 90), 8, 1.2f);
  }
}

void sphere_inset(const WindowState& s, const LabCurves& curves, const anim::Clip& clip, float side) {
  const ImVec2 p0 = ImGui::GetCursorScreenPos();
  ImGui::Dummy(ImVec2(side, side));
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->AddRectFilled(p0, ImVec2(p0.x + side, p0.y + side), kPlotBackground);
  const SphereView view{ImVec2(p0.x + side / 2, p0.y + side / 2 + 5.0f), side / 2 - 10.0f};
  dl->AddCircle(view.centre, view.radius, IM_COL32(255, 255, 255, 90), 48);
  bool front = false;
  ImVec2 prev;
  for (int i = 0; i <= 48; ++i) {  // the equator, for orientation
    const float a = 6.2831853f * static_cast<float>(i) / 48.0f;
    const ImVec2 q = view.project(glm::vec3(std::cos(a), 0.0f, std::sin(a)), front);
    if (i > 0) dl->AddLine(prev, q, front ? kGrid : IM_COL32(255, 255, 255, 15));
    prev = q;
  }
  for (std::size_t i = 0; i < s.compare_methods.size(); ++i)
    sphere_path(dl, view, curves, s.compare_methods[i], 1.5f + 0.5f * static_cast<float>(i));
  for (anim::Method m : s.compare_methods) {
    const ImVec2 now = view.project(anim::forward_axis(clip, m, s.clock.time()), front);
    dl->AddCircleFilled(now, 3.5f, colour(m, front ? 255 : 110));
  }
  dl->AddText(ImVec2(p0.x + 3, p0.y + 1), IM_COL32(255, 255, 255, 200),
              side < 100 ? "forward" : "forward axis");
}

// Each selected method's |ω| at the current time, in its colour, beside the sphere.
void speed_now(const WindowState& s, const anim::Clip& clip) {
  ImGui::BeginGroup();
  ImGui::TextUnformatted("|w| now, rad/s");
  for (anim::Method m : s.compare_methods)
    ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(colour(m)), "%-6s %6.3f", anim::method_name(m),
                       static_cast<double>(anim::angular_speed(clip, m, s.clock.time())));
  ImGui::TextDisabled("rings: %.2g s", static_cast<double>(kDotSpacing));  // apart, along each path
  ImGui::EndGroup();
}

}  // namespace

PanelRect draw_lab_panel(WindowState& state, const LabCurves& curves, const anim::Clip& clip,
                         const std::string& clip_name, ImVec2 bottom_left, float width, float scale) {
  ImGui::SetNextWindowPos(bottom_left, ImGuiCond_Always, ImVec2(0.0f, 1.0f));
  ImGui::SetNextWindowSizeConstraints(ImVec2(width, 0), ImVec2(width, FLT_MAX));
  ImGui::SetNextWindowBgAlpha(0.6f);
  PanelRect r{"lab"};
  if (ImGui::Begin("Interpolation lab", nullptr, kAnchored)) {
    const float inner = width - 2 * ImGui::GetStyle().WindowPadding.x;
    clip_combo(state, clip_name);
    method_checkboxes(state);
    speed_plot(state, curves, clip, inner, scale);
    sphere_inset(state, curves, clip, std::clamp(std::round(inner * 0.5f * scale), kMinSphere, kMaxSphere));
    ImGui::SameLine();
    speed_now(state, clip);
    const ImVec2 p = ImGui::GetWindowPos(), sz = ImGui::GetWindowSize();
    r = {"lab", p.x, p.y, sz.x, sz.y};
  }
  ImGui::End();
  return r;
}

void draw_cell_labels(const render::GridLayout& grid, std::span<const render::CellLabel> labels) {
  ImDrawList* dl = ImGui::GetBackgroundDrawList();
  const std::size_t n = std::min(grid.cells.size(), labels.size());
  const auto col = [](render::Rgba c) { return IM_COL32(c[0], c[1], c[2], c[3]); };
  for (std::size_t i = 0; i < n; ++i) {
    const std::string_view name = labels[i].text;
    const render::LabelPlacement p = render::label_placement(grid.cells[i], name);
    if (p.box_width == 0) continue;
    const auto at = [](int x, int y) { return ImVec2(static_cast<float>(x), static_cast<float>(y)); };
    dl->AddRectFilled(at(p.box_x, p.box_y), at(p.box_x + p.box_width, p.box_y + p.box_height),
                      col(render::kLabelBox));
    dl->AddRectFilled(at(p.swatch_x, p.swatch_y), at(p.swatch_x + p.swatch_side, p.swatch_y + p.swatch_side),
                      col(labels[i].colour));
    dl->AddText(at(p.text_x, p.text_y), col(render::kLabelText), name.data(), name.data() + name.size());
  }
}

}  // namespace qs::app
