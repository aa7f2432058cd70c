#include "app/core/window_state.h"

#include <algorithm>
#include <cstdio>

#include "app/core/compare_options.h"

namespace qs::app {

void toggle_pause(WindowState& s) {
  s.clock.set_paused(!s.clock.paused());
}

void change_speed(WindowState& s, double factor) {
  s.clock.set_speed(std::clamp(s.clock.speed() * factor, kMinSpeed, kMaxSpeed));
}

void step(WindowState& s, int direction) {
  if (!s.clock.paused()) return;
  s.clock.seek(double(s.clock.time()) + direction * kStepSeconds);
}

void restart(WindowState& s) {
  s.clock.restart();
}

void toggle_interactive(WindowState& s) {
  s.interactive = !s.interactive;
  s.status = s.interactive ? "interactive: trilinear filtering while the camera moves"
                           : "interactive off: anisotropic filtering always";
}

void toggle_compare(WindowState& s) {
  s.compare = !s.compare;
  s.compare_changed = true;
  if (s.compare) s.compare_skin = false;
  s.status =
      s.compare ? "compare: one view per interpolation method (C again for the single view)" : "compare off";
}

void toggle_compare_skin(WindowState& s) {
  if (!s.has_skin && !s.compare_skin) {
    s.status = "LBS | DQS: the model has no skin (start with a skinned --model, e.g. twist_rig.glb)";
    return;
  }
  s.compare_skin = !s.compare_skin;
  if (s.compare_skin && s.compare) toggle_compare(s);
  s.status =
      s.compare_skin ? "LBS | DQS: one view per skinning (L again for the single view)" : "LBS | DQS off";
}

std::vector<render::CellLabel> compare_cell_labels(const WindowState& s) {
  if (s.compare) return render::method_labels(s.compare_methods);
  if (s.compare_skin) return render::skin_labels(kCompareSkinModes);
  return {};
}

bool compare_method_selected(const WindowState& s, anim::Method m) {
  return std::find(s.compare_methods.begin(), s.compare_methods.end(), m) != s.compare_methods.end();
}

void set_compare_method(WindowState& s, anim::Method m, bool on) {
  auto& v = s.compare_methods;
  const auto it = std::find(v.begin(), v.end(), m);
  if (on && it == v.end()) v.push_back(m);
  if (on || it == v.end()) return;
  if (v.size() == 1) {
    s.status =
        std::string("compare: ") + anim::method_name(m) + " is the only method shown; select another first";
    return;
  }
  v.erase(it);
}

std::string stats_text(const WindowStats& st) {
  char rate[64];
  if (st.idle)
    std::snprintf(rate, sizeof rate, "idle, last frame %.1f ms", st.last_frame_ms);
  else if (st.fps > 0.0)
    std::snprintf(rate, sizeof rate, "%.1f fps  %.1f ms", st.fps, st.frame_ms);
  else
    std::snprintf(rate, sizeof rate, "frame %.1f ms", st.last_frame_ms);
  char text[192];
  std::snprintf(text, sizeof text, "%s (CPU %.2f ms)  %ux%u %s  MSAA %ux  %llu frames", rate, st.cpu_ms,
                st.width, st.height, st.present_mode.c_str(), st.msaa,
                static_cast<unsigned long long>(st.frames));
  return text;
}

std::string window_title(const WindowStats& st) {
  if (st.idle) return "quatskull - idle";
  if (st.fps <= 0.0) return "quatskull";
  char title[64];
  std::snprintf(title, sizeof title, "quatskull - %.1f fps", st.fps);
  return title;
}

bool editor_requests_pending(const WindowState& s) {
  return s.want_undo || s.want_redo || s.want_save || s.want_close_popups || s.quit.save_then_quit ||
         s.quit.prompt != s.quit.shown || s.focus_request.has_value() || !s.field_edits.empty() ||
         s.want_next_clip;
}

void follow_clip(WindowState& s, const anim::Clip& clip) {
  anim::PlaybackClock c(clip.start_time(), clip.end_time(), clip.loop());
  c.set_speed(s.clock.speed());
  c.set_paused(s.clock.paused());
  c.seek(s.clock.time());
  s.clock = c;
}

void compare_cell_worlds(const WindowState& s, const anim::Clip& clip, const glm::mat4& world, float t,
                         std::vector<glm::mat4>& worlds, std::vector<render::SkinMode>& skins) {
  worlds.clear();
  skins.clear();
  if (s.compare_skin && s.has_skin) {
    skins.assign(kCompareSkinModes.begin(), kCompareSkinModes.end());
    worlds.assign(skins.size(), world);
  }
  if (!s.compare) return;
  for (anim::Method m : s.compare_methods) worlds.push_back(anim::world_matrix_with(clip, m, t));
}

}  // namespace qs::app
