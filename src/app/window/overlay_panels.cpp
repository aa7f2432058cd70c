#include "app/window/overlay_panels.h"

#include <cstdio>

#include <imgui.h>

namespace qs::app {

const char* const kControlsHelp =
    "W/S/A/D     move the camera (10 units/s)\n"
    "left drag   look around (0.25 deg/pixel)\n"
    "Space       pause / resume\n"
    "[ / ]       halve / double the playback speed\n"
    "Left/Right  step 1/30 s back / forward (paused)\n"
    "Home        restart the animation\n"
    "F2          toggle 4x MSAA\n"
    "F12         save a screenshot PNG (scene only)\n"
    "M           show / hide the motion path\n"
    "Tab         show / hide the overlay\n"
    "Esc         quit";

namespace {

const ImVec4 kErrorColor{1.0f, 0.45f, 0.4f, 1.0f};

void stats_and_playback(WindowState& s, const LiveKeyframes& keys, const WindowStats& st) {
  const anim::Clip& clip = keys.clip();
  ImGui::SetNextWindowPos(ImVec2(8, 8), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(300, 0), ImGuiCond_FirstUseEver);
  if (!ImGui::Begin("quatskull")) {
    ImGui::End();
    return;
  }
  ImGui::Text("%.1f fps  %.2f ms/frame  (CPU %.2f ms)", st.fps, st.frame_ms, st.cpu_ms);
  ImGui::Text("%ux%u  %s  MSAA %ux  %llu frames", st.width, st.height, st.present_mode, st.msaa,
              static_cast<unsigned long long>(st.frames));
  ImGui::Separator();
  float t = s.clock.time();
  const float t0 = clip.start_time(), t1 = clip.end_time() > t0 ? clip.end_time() : t0 + 1.0f;
  ImGui::SetNextItemWidth(-1);
  if (ImGui::SliderFloat("##time", &t, t0, t1, "t = %.3f s")) s.clock.seek(t);
  if (ImGui::Button(s.clock.paused() ? "Play" : "Pause", ImVec2(60, 0))) toggle_pause(s);
  ImGui::SameLine();
  if (ImGui::Button("Restart")) restart(s);
  ImGui::SameLine();
  if (ImGui::ArrowButton("##back", ImGuiDir_Left)) {
    s.clock.set_paused(true);
    step(s, -1);
  }
  ImGui::SameLine();
  if (ImGui::ArrowButton("##fwd", ImGuiDir_Right)) {
    s.clock.set_paused(true);
    step(s, +1);
  }
  if (ImGui::Button("1/2x")) change_speed(s, 0.5);
  ImGui::SameLine();
  if (ImGui::Button("2x")) change_speed(s, 2.0);
  ImGui::SameLine();
  float speed = static_cast<float>(s.clock.speed());
  ImGui::SetNextItemWidth(-1);
  if (ImGui::SliderFloat("##speed", &speed, float(kMinSpeed), float(kMaxSpeed), "speed %.3gx",
                         ImGuiSliderFlags_Logarithmic))
    s.clock.set_speed(speed);
  ImGui::Checkbox("motion path (M)", &s.show_path);
  ImGui::SameLine();
  bool msaa = s.msaa > 1;
  if (ImGui::Checkbox("4x MSAA (F2)", &msaa)) s.want_msaa_change = true;
  if (ImGui::Button("Screenshot (F12)")) s.want_screenshot = true;
  if (!s.status.empty()) ImGui::TextWrapped("%s", s.status.c_str());
  if (!keys.error().empty()) {
    // Also here, so the problem is seen even with the keyframes panel collapsed.
    ImGui::PushStyleColor(ImGuiCol_Text, kErrorColor);
    ImGui::TextWrapped("%s", keys.error().c_str());
    ImGui::PopStyleColor();
  }
  ImGui::End();
}

// The keys as a table; a click selects a row.
void key_list(WindowState& s, const std::vector<KeyRow>& rows) {
  const ImGuiTableFlags flags = ImGuiTableFlags_Borders | ImGuiTableFlags_RowBg | ImGuiTableFlags_ScrollY |
                                ImGuiTableFlags_SizingFixedFit;
  const float height = ImGui::GetTextLineHeightWithSpacing() * (std::min<float>(rows.size(), 6.0f) + 1.5f);
  if (!ImGui::BeginTable("keys", 5, flags, ImVec2(0, height))) return;
  ImGui::TableSetupScrollFreeze(0, 1);
  ImGui::TableSetupColumn("time");
  ImGui::TableSetupColumn("translation");
  ImGui::TableSetupColumn("scale");
  ImGui::TableSetupColumn("axis");
  ImGui::TableSetupColumn("deg");
  ImGui::TableHeadersRow();
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const KeyRow& r = rows[i];
    char label[64];
    std::snprintf(label, sizeof label, "%.3g##row%zu", static_cast<double>(r.time), i);
    ImGui::TableNextRow();
    ImGui::TableSetColumnIndex(0);
    if (ImGui::Selectable(label, s.selected_key == static_cast<int>(i), ImGuiSelectableFlags_SpanAllColumns))
      s.selected_key = static_cast<int>(i);
    ImGui::TableSetColumnIndex(1);
    ImGui::Text("%.3g %.3g %.3g", r.translation.x, r.translation.y, r.translation.z);
    ImGui::TableSetColumnIndex(2);
    ImGui::Text("%.3g %.3g %.3g", r.scale.x, r.scale.y, r.scale.z);
    ImGui::TableSetColumnIndex(3);
    ImGui::Text("%.2f %.2f %.2f", r.axis.x, r.axis.y, r.axis.z);
    ImGui::TableSetColumnIndex(4);
    ImGui::Text("%.1f", r.degrees);
  }
  ImGui::EndTable();
}

// The selected key's fields; a change goes through LiveKeyframes::edit.
void key_editor(const WindowState& s, LiveKeyframes& keys) {
  const std::size_t i = static_cast<std::size_t>(s.selected_key);
  KeyRow r = keys.rows()[i];
  bool changed = false;
  ImGui::PushItemWidth(-90);
  changed |= ImGui::DragFloat("time", &r.time, 0.01f, 0.0f, 0.0f, "%.3f s");
  changed |= ImGui::DragFloat3("translation", &r.translation.x, 0.05f);
  changed |= ImGui::DragFloat3("scale", &r.scale.x, 0.01f, 0.001f, 1000.0f);
  changed |= ImGui::DragFloat3("axis", &r.axis.x, 0.01f);
  changed |= ImGui::DragFloat("degrees", &r.degrees, 0.5f, -720.0f, 720.0f, "%.1f");
  changed |= ImGui::Checkbox("step (hold until the next key)", &r.step);
  ImGui::PopItemWidth();
  if (changed) keys.edit(i, r);
}

// Add after / Delete / loop / Save.
void key_actions(WindowState& s, LiveKeyframes& keys, FileWatcher& watcher) {
  if (ImGui::Button("Add after")) {
    keys.add_after(static_cast<std::size_t>(s.selected_key));
    if (keys.rows().size() > 1) ++s.selected_key;
  }
  ImGui::SameLine();
  if (ImGui::Button("Delete") && !keys.rows().empty()) keys.remove(static_cast<std::size_t>(s.selected_key));
  ImGui::SameLine();
  bool loop = keys.loop();
  if (ImGui::Checkbox("loop", &loop)) keys.set_loop(loop);
  ImGui::SameLine();
  if (ImGui::Button(keys.dirty() ? "Save*" : "Save")) {
    if (keys.save()) {
      watcher.rebaseline();  // our own write is not a reload
      s.status = "saved " + keys.path().string();
    }
  }
}

void keyframe_table(WindowState& s, LiveKeyframes& keys, FileWatcher& watcher) {
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(ImVec2(vp->Size.x - 8, 8), ImGuiCond_FirstUseEver, ImVec2(1, 0));
  ImGui::SetNextWindowSize(ImVec2(410, 0), ImGuiCond_FirstUseEver);
  if (!ImGui::Begin("Keyframes")) {
    ImGui::End();
    return;
  }
  ImGui::TextWrapped("%s%s", keys.path().c_str(), keys.dirty() ? "  (edited, not saved)" : "");
  if (!keys.error().empty()) ImGui::TextColored(kErrorColor, "%s", keys.error().c_str());
  const int n = static_cast<int>(keys.rows().size());
  if (s.selected_key >= n) s.selected_key = n - 1;
  if (s.selected_key < 0) s.selected_key = 0;
  key_list(s, keys.rows());
  if (n > 0) key_editor(s, keys);
  key_actions(s, keys, watcher);
  ImGui::End();
}

void help() {
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(ImVec2(8, vp->Size.y - 8), ImGuiCond_FirstUseEver, ImVec2(0, 1));
  ImGui::SetNextWindowCollapsed(false, ImGuiCond_FirstUseEver);
  if (ImGui::Begin("Controls", nullptr, ImGuiWindowFlags_AlwaysAutoResize))
    ImGui::TextUnformatted(kControlsHelp);
  ImGui::End();
}

}  // namespace

void draw_panels(WindowState& state, LiveKeyframes& keys, FileWatcher& watcher, const WindowStats& stats) {
  stats_and_playback(state, keys, stats);
  keyframe_table(state, keys, watcher);
  help();
}

}  // namespace qs::app
