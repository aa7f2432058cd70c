// The motion path (see overlay_panels.h): projected on the CPU with the camera's view-projection, drawn
// with ImGui lines, so it needs no pipeline of its own and stays out of the scene image.
#include <algorithm>
#include <cmath>

#include <imgui.h>
#include <glm/vec4.hpp>

#include "app/window/overlay_panels.h"
#include "math/quat.h"

namespace qs::app {

namespace {

constexpr float kMinW = 0.1f;         // points this close to (or behind) the eye are not drawn
constexpr float kGizmoLength = 1.5f;  // world units
constexpr int kMaxSamples = 2000;     // polyline vertices over the whole clip

struct Projector {
  glm::mat4 vp;
  float w, h;
  // false when the point is behind the camera.
  bool operator()(glm::vec3 p, ImVec2& out) const {
    const glm::vec4 c = vp * glm::vec4(p, 1.0f);
    if (c.w < kMinW) return false;
    // Vulkan NDC: x right, y down (the projection already flips y), both in [-1, 1].
    out = ImVec2((c.x / c.w * 0.5f + 0.5f) * w, (c.y / c.w * 0.5f + 0.5f) * h);
    return true;
  }
};

void line(ImDrawList* dl, const Projector& proj, glm::vec3 a, glm::vec3 b, ImU32 color, float thickness) {
  ImVec2 pa, pb;
  if (proj(a, pa) && proj(b, pb)) dl->AddLine(pa, pb, color, thickness);
}

}  // namespace

void draw_motion_path(const anim::Clip& clip, float time, const glm::mat4& view_proj, float width,
                      float height) {
  if (clip.empty()) return;
  ImDrawList* dl = ImGui::GetBackgroundDrawList();
  const Projector proj{view_proj, width, height};
  const float t0 = clip.start_time(), t1 = clip.end_time();
  const int n = std::clamp(static_cast<int>((t1 - t0) * 30.0f), 1, kMaxSamples);
  anim::Sampler sampler(clip);  // forward through the clip: amortized O(1) per point
  glm::vec3 prev = sampler.sample(t0).translation;
  for (int i = 1; i <= n; ++i) {
    const glm::vec3 p =
        sampler.sample(t0 + (t1 - t0) * static_cast<float>(i) / static_cast<float>(n)).translation;
    line(dl, proj, prev, p, IM_COL32(255, 220, 80, 230), 2.0f);
    prev = p;
  }
  const ImU32 axis_colors[3] = {IM_COL32(255, 70, 70, 255), IM_COL32(70, 255, 70, 255),
                                IM_COL32(90, 140, 255, 255)};
  for (const anim::Keyframe& k : clip.keys()) {
    // The same rotation matrix the world matrix uses, so a gizmo's axes are the skull's axes at that key.
    const glm::mat3 r = math::to_matrix(k.rotation);
    for (int a = 0; a < 3; ++a)
      line(dl, proj, k.translation, k.translation + kGizmoLength * r[a], axis_colors[a], 2.0f);
    ImVec2 c;
    if (proj(k.translation, c)) dl->AddCircleFilled(c, 3.5f, IM_COL32(255, 255, 255, 255));
  }
  ImVec2 now;
  if (proj(sampler.sample(time).translation, now))
    dl->AddCircle(now, 7.0f, IM_COL32(255, 220, 80, 255), 0, 2.0f);
}

}  // namespace qs::app
