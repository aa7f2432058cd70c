// The interpolation lab's panel and cell labels (see overlay_lab.h), drawn with ImGui's draw lists.
#include "app/window/overlay_lab.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <imgui.h>

namespace qs::app {

namespace {

constexpr float kMargin = 6.0f;  // as the other anchored panels (overlay_panels.cpp)
constexpr ImGuiWindowFlags kAnchored = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
                                       ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_AlwaysAutoResize |
                                       ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoTitleBar;
// The |ω(t)| plot is 30 % of the window's width within these bounds, 0.4 times as high; the
// forward-axis inset is a square as high as the plot.
constexpr float kMinPlotWidth = 236.0f, kMaxPlotWidth = 520.0f, kPlotAspect = 0.4f;
// The inset's fixed view of the sphere: yawed and pitched so that paths near the poles and the
// equator both stay visible (a view straight down +z would fold the front and back halves together).
constexpr float kSphereYaw = 0.6f, kSpherePitch = 0.45f;  // radians
const ImU32 kPlotBackground = IM_COL32(10, 10, 14, 200);
const ImU32 kGrid = IM_COL32(255, 255, 255, 40);
const ImU32 kTimeMarker = IM_COL32(255, 255, 255, 220);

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

// |ω(t)| of every selected method over the clip; a vertical line at the current time, ticks at keys.
void speed_plot(const WindowState& s, const LabCurves& curves, const anim::Clip& clip, float time,
                ImVec2 size) {
  const ImVec2 p0 = ImGui::GetCursorScreenPos();
  const ImVec2 p1(p0.x + size.x, p0.y + size.y);
  ImGui::Dummy(ImVec2(size.x, size.y));
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->AddRectFilled(p0, p1, kPlotBackground);
  // Up to the fastest selected method, but at most 3x slerp's peak: matrix lerp's spike where its
  // matrix nearly collapses would otherwise flatten every other curve (clipped curves run along the top).
  float top = 0.0f;
  for (anim::Method m : s.compare_methods) top = std::max(top, curves.of(m).max_speed);
  const float slerp_peak = curves.of(anim::Method::Slerp).max_speed;
  if (slerp_peak > 0.0f) top = std::min(top, 3.0f * slerp_peak);
  top = top > 0.0f ? top * 1.1f : 1.0f;
  const float t0 = curves.times.front(), t1 = curves.times.back();
  const float span = t1 > t0 ? t1 - t0 : 1.0f;
  const auto x_of = [&](float t) { return p0.x + (t - t0) / span * size.x; };
  const auto y_of = [&](float w) { return p1.y - std::clamp(w / top, 0.0f, 1.0f) * (size.y - 14.0f); };
  for (float k : clip.times()) dl->AddLine(ImVec2(x_of(k), p0.y + 14.0f), ImVec2(x_of(k), p1.y), kGrid);
  std::vector<ImVec2> pts(curves.times.size());
  for (anim::Method m : s.compare_methods) {
    const LabCurve& c = curves.of(m);
    for (std::size_t i = 0; i < pts.size(); ++i) pts[i] = ImVec2(x_of(curves.times[i]), y_of(c.speed[i]));
    dl->AddPolyline(pts.data(), static_cast<int>(pts.size()), colour(m), 0, 2.0f);
  }
  dl->AddLine(ImVec2(x_of(time), p0.y + 14.0f), ImVec2(x_of(time), p1.y), kTimeMarker, 1.0f);
  char text[64];
  std::snprintf(text, sizeof text, "|w(t)| rad/s, top %.2f", static_cast<double>(top));
  dl->AddText(ImVec2(p0.x + 3, p0.y + 1), IM_COL32(255, 255, 255, 200), text);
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

void sphere_inset(const WindowState& s, const LabCurves& curves, const anim::Clip& clip, float time,
                  float side) {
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
  for (anim::Method m : s.compare_methods) {
    const LabCurve& c = curves.of(m);
    for (std::size_t i = 1; i < c.forward.size(); ++i) {
      bool fa = false, fb = false;
      const ImVec2 a = view.project(c.forward[i - 1], fa), b = view.project(c.forward[i], fb);
      dl->AddLine(a, b, colour(m, fa && fb ? 255 : 70), 1.5f);
    }
    const ImVec2 now = view.project(anim::forward_axis(clip, m, time), front);
    dl->AddCircleFilled(now, 3.0f, colour(m, front ? 255 : 110));
  }
  dl->AddText(ImVec2(p0.x + 3, p0.y + 1), IM_COL32(255, 255, 255, 200), "forward axis");
}

}  // namespace

PanelRect draw_lab_panel(WindowState& state, const LabCurves& curves, const anim::Clip& clip, float bottom,
                         bool right) {
  const float x = right ? ImGui::GetMainViewport()->Size.x - kMargin : kMargin;
  ImGui::SetNextWindowPos(ImVec2(x, bottom - kMargin), ImGuiCond_Always, ImVec2(right ? 1.0f : 0.0f, 1.0f));
  ImGui::SetNextWindowBgAlpha(0.6f);
  PanelRect r{"lab"};
  if (ImGui::Begin("Interpolation lab", nullptr, kAnchored)) {
    const float time = state.clock.time();
    const float plot_width =
        std::clamp(ImGui::GetMainViewport()->Size.x * 0.3f, kMinPlotWidth, kMaxPlotWidth);
    const ImVec2 plot(plot_width, std::round(plot_width * kPlotAspect));
    method_checkboxes(state);
    speed_plot(state, curves, clip, time, plot);
    ImGui::SameLine();
    sphere_inset(state, curves, clip, time, plot.y);
    const ImVec2 p = ImGui::GetWindowPos(), sz = ImGui::GetWindowSize();
    r = {"lab", p.x, p.y, sz.x, sz.y};
  }
  ImGui::End();
  return r;
}

void draw_cell_labels(const render::GridLayout& grid, std::span<const anim::Method> methods) {
  ImDrawList* dl = ImGui::GetBackgroundDrawList();
  const std::size_t n = std::min(grid.cells.size(), methods.size());
  const auto col = [](render::Rgba c) { return IM_COL32(c[0], c[1], c[2], c[3]); };
  for (std::size_t i = 0; i < n; ++i) {
    const char* name = anim::method_name(methods[i]);
    const render::LabelPlacement p = render::label_placement(grid.cells[i], name);
    if (p.box_width == 0) continue;
    const auto at = [](int x, int y) { return ImVec2(static_cast<float>(x), static_cast<float>(y)); };
    dl->AddRectFilled(at(p.box_x, p.box_y), at(p.box_x + p.box_width, p.box_y + p.box_height),
                      col(render::kLabelBox));
    dl->AddRectFilled(at(p.swatch_x, p.swatch_y), at(p.swatch_x + p.swatch_side, p.swatch_y + p.swatch_side),
                      col(render::method_colour(methods[i])));
    dl->AddText(at(p.text_x, p.text_y), col(render::kLabelText), name);
  }
}

}  // namespace qs::app
