// The overlay's panels in a headless ImGui context (widgets built, nothing drawn: no GPU, no window):
// the interactive-mode checkbox on the stats line turns the mode off and on again, as the I key does.
#include <cstdint>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <imgui.h>

#include "app/core/compare_layout.h"
#include "app/core/file_watcher.h"
#include "app/core/lab_curves.h"
#include "app/core/live_keyframes.h"
#include "app/core/window_state.h"
#include "app/window/overlay_editor.h"
#include "app/window/overlay_panels.h"
#include "app/window/overlay_prompt.h"
#include "support/files.h"

namespace {

using qs::app::PanelRect;

const char* kKeys = R"({"version": 1, "loop": true, "keyframes": [
  {"time": 0, "translation": [0, 0, 0], "scale": 1, "rotation": {"axis": [0, 1, 0], "degrees": 0}},
  {"time": 2, "translation": [4, 0, 0], "scale": 1, "rotation": {"axis": [0, 1, 0], "degrees": 90}}]}
)";

// An ImGui context of an 800x600 window (or `width` x `height`) with its font atlas built (what NewFrame
// needs) and no backend, playing `file` (kKeys).
class HeadlessOverlay {
 public:
  explicit HeadlessOverlay(int width = 800, int height = 600, const char* file = "keys.json")
      : dir_("overlay_panels"), keys_(dir_.write(file, kKeys), log()), watcher_(keys_.path()) {
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;
    io.DisplaySize = ImVec2(float(width), float(height));
    io.DeltaTime = 1.0f / 30.0f;
    unsigned char* pixels = nullptr;
    int w = 0, h = 0;
    io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);
    stats_.width = std::uint32_t(width);
    stats_.height = std::uint32_t(height);
    stats_.present_mode = "FIFO";
  }
  ~HeadlessOverlay() { ImGui::DestroyContext(); }
  HeadlessOverlay(const HeadlessOverlay&) = delete;
  HeadlessOverlay& operator=(const HeadlessOverlay&) = delete;

  // One frame with the mouse at (x, y), its left button down or up; returns the panels drawn.
  std::vector<PanelRect> frame(float x, float y, bool down) {
    ImGuiIO& io = ImGui::GetIO();
    io.MousePos = ImVec2(x, y);
    io.MouseDown[0] = down;
    ImGui::NewFrame();
    qs::app::close_popups_if_asked(state);  // as the window's overlay frame does
    if (extra) extra();
    std::vector<PanelRect> panels = qs::app::draw_panels(state, keys_, watcher_, stats_, lab, column);
    qs::app::draw_quit_prompt(state);
    ImGui::Render();
    return panels;
  }
  // A left click at (x, y): button down in one frame, up in the next, then the mouse moves away.
  void click(float x, float y) {
    frame(x, y, true);
    frame(x, y, false);
    frame(-1000, -1000, false);
  }

  qs::app::WindowState state;
  std::function<void()> extra;              // more widgets at the start of each frame
  const qs::app::LabCurves* lab = nullptr;  // compare mode's lab panel with these curves
  qs::render::CellRect column{};            // in this column (compare_layout.h)
  qs::app::LiveKeyframes& keys() { return keys_; }

 private:
  static std::FILE* log() {
    static std::FILE* sink = std::tmpfile();  // the keyframes' "loaded" lines stay out of the test output
    return sink;
  }
  qs::test::ScratchDir dir_;
  qs::app::LiveKeyframes keys_;
  qs::app::FileWatcher watcher_;
  qs::app::WindowStats stats_;
};

PanelRect stats_panel(const std::vector<PanelRect>& panels) {
  for (const PanelRect& p : panels)
    if (std::string(p.name) == "stats") return p;
  ADD_FAILURE() << "no stats panel";
  return {};
}

TEST(OverlayPanels, StatsLineCheckboxTogglesInteractiveMode) {
  HeadlessOverlay o;
  ASSERT_TRUE(o.state.interactive);  // on by default
  o.frame(-1000, -1000, false);      // auto-sized windows take their size in the first frames
  const PanelRect stats = stats_panel(o.frame(-1000, -1000, false));
  ASSERT_GT(stats.width * stats.height, 0.0f);
  // Click every 3 pixels over the stats panel until one turns interactive mode off; the others must
  // change nothing (the stats text is not a control).
  bool found = false;
  float hit_x = 0, hit_y = 0;
  for (float y = stats.y + 1; y < stats.y + stats.height && !found; y += 3)
    for (float x = stats.x + 1; x < stats.x + stats.width && !found; x += 3) {
      o.click(x, y);
      if (!o.state.interactive) {
        found = true;
        hit_x = x;
        hit_y = y;
      }
    }
  ASSERT_TRUE(found) << "no click on the stats line turned interactive mode off";
  EXPECT_EQ(o.state.status, "interactive off: anisotropic filtering always");
  o.click(hit_x, hit_y);
  EXPECT_TRUE(o.state.interactive);
  EXPECT_EQ(o.state.status, "interactive: trilinear filtering while the camera moves");
  // The same action as the I key.
  qs::app::toggle_interactive(o.state);
  EXPECT_FALSE(o.state.interactive);
  o.click(hit_x, hit_y);
  EXPECT_TRUE(o.state.interactive);
}

TEST(OverlayPanels, WithASkinTheStatsLineSwitchesLbsAndDqs) {
  HeadlessOverlay o;
  o.state.has_skin = true;  // a skinned model: the skinning switch under the stats
  o.frame(-1000, -1000, false);
  const PanelRect stats = stats_panel(o.frame(-1000, -1000, false));
  // Click every 3 pixels over the stats panel until one picks DQS; then a click that picks LBS again.
  float dqs_x = -1, dqs_y = -1;
  for (float y = stats.y + 1; y < stats.y + stats.height && dqs_x < 0; y += 3)
    for (float x = stats.x + 1; x < stats.x + stats.width && dqs_x < 0; x += 3) {
      o.click(x, y);
      if (o.state.skin_dqs) dqs_x = x, dqs_y = y;
      o.state.interactive = true;  // a click on the interactive checkbox is not what is tested here
      o.state.compare_skin = false;
    }
  ASSERT_GE(dqs_x, 0.0f) << "no click on the stats line picked DQS";
  o.click(dqs_x, dqs_y);
  EXPECT_TRUE(o.state.skin_dqs);  // a radio button: clicking DQS again keeps DQS
  bool lbs = false;
  for (float x = stats.x + 1; x < dqs_x && !lbs; x += 3) {  // LBS sits left of DQS on the same line
    o.click(x, dqs_y);
    lbs = !o.state.skin_dqs;
  }
  EXPECT_TRUE(lbs) << "no click left of DQS picked LBS";
  // Without a skin there is nothing to switch: the same click changes nothing.
  o.state.has_skin = false;
  o.frame(-1000, -1000, false);
  o.click(dqs_x, dqs_y);
  EXPECT_FALSE(o.state.skin_dqs);
}

TEST(OverlayPanels, TextOfTheStatsLineIsNotAToggle) {
  HeadlessOverlay o;
  o.frame(-1000, -1000, false);
  const PanelRect stats = stats_panel(o.frame(-1000, -1000, false));
  o.click(stats.x + 12, stats.y + 10);  // on "fps" at the start of the line
  EXPECT_TRUE(o.state.interactive);
  EXPECT_EQ(o.state.status, "");
}

PanelRect keyframes_panel(const std::vector<PanelRect>& panels) {
  for (const PanelRect& p : panels)
    if (std::string(p.name) == "keyframes") return p;
  ADD_FAILURE() << "no keyframes panel";
  return {};
}

TEST(OverlayPanels, OnlyTheQuaternionAndEulerTablesWidenTheKeyframesPanel) {
  HeadlessOverlay o;
  o.frame(-1000, -1000, false);
  const PanelRect axis_angle = keyframes_panel(o.frame(-1000, -1000, false));
  EXPECT_FLOAT_EQ(axis_angle.width, 240.0f);  // 30 % of 800, as before the other displays existed
  for (auto d : {qs::app::RotationDisplay::Quaternion, qs::app::RotationDisplay::Euler}) {
    o.state.rotation_display = d;
    o.frame(-1000, -1000, false);
    const PanelRect wide = keyframes_panel(o.frame(-1000, -1000, false));
    EXPECT_GT(wide.width, axis_angle.width + 100.0f);  // room for "0.156 0.156 0.312 0.924" and the arc
    EXPECT_LE(wide.x + wide.width, 800.0f);
    EXPECT_GE(wide.x, 400.0f);  // the left half of the scene stays clear
  }
}

// At 640x480 the panel's 220 pixels cut "skull.json *" in the Clips menu: the panel is as wide as its
// first line needs (ImGui's own measures: the checkbox, the combo's padding, text and arrow, the
// button); a longer name widens it no more than to the 800x600 panel's width, and at 800x600 and up the
// panel keeps its 30 % whatever the name.
TEST(OverlayPanels, TheFileNameAndItsStarFitAt640x480) {
  HeadlessOverlay o(640, 480, "skull.json");
  qs::app::KeyRow r = o.keys().rows()[1];
  r.translation.x = 5.0f;
  ASSERT_TRUE(o.keys().edit(1, r));  // the star
  o.frame(-1000, -1000, false);
  const PanelRect p = keyframes_panel(o.frame(-1000, -1000, false));
  const ImGuiStyle& st = ImGui::GetStyle();
  const float h = ImGui::GetFrameHeight();
  const float need = 2 * st.WindowPadding.x + (h + st.ItemInnerSpacing.x + ImGui::CalcTextSize("loop").x) +
                     st.ItemSpacing.x + (st.FramePadding.x + ImGui::CalcTextSize("skull.json *").x + h) +
                     st.ItemSpacing.x + (ImGui::CalcTextSize("Revert").x + 2 * st.FramePadding.x);
  EXPECT_GT(need, 220.0f);  // what the panel was
  EXPECT_GE(p.width, need);
  EXPECT_LE(p.width, need + 1.0f);  // no wider than that
  EXPECT_LE(p.x + p.width, 640.0f);
}

TEST(OverlayPanels, ALongFileNameWidensA640x480PanelOnlyToThe800x600Width) {
  HeadlessOverlay o(640, 480, "a_keyframes_file_with_a_name_much_too_long_for_any_panel.json");
  o.frame(-1000, -1000, false);
  EXPECT_FLOAT_EQ(keyframes_panel(o.frame(-1000, -1000, false)).width, 240.0f);
}

TEST(OverlayPanels, ALongFileNameDoesNotWidenThePanelFrom800x600Up) {
  for (const int w : {800, 960}) {
    HeadlessOverlay o(w, 600, "a_keyframes_file_with_a_name_much_too_long_for_any_panel.json");
    o.frame(-1000, -1000, false);
    EXPECT_FLOAT_EQ(keyframes_panel(o.frame(-1000, -1000, false)).width, 0.3f * float(w)) << w;
  }
}

// A name cut for the Clips menu ends on a whole UTF-8 character before its "...": a lone lead byte would
// take the first dot with it and show as a stray glyph.
TEST(OverlayPanels, ACutFileNameKeepsWholeUtf8Characters) {
  HeadlessOverlay o;
  std::string name;
  for (int i = 0; i < 40; ++i) name += "\xc3\xa9";  // U+00E9, two bytes
  name += ".json";
  int cut = 0;
  o.extra = [&] {
    EXPECT_EQ(qs::app::fit_file_name("skull.json", " *", 300.0f), "skull.json *");
    for (int room = 40; room < 300; ++room) {
      const std::string shown = qs::app::fit_file_name(name, " *", float(room));
      EXPECT_LE(ImGui::CalcTextSize(shown.c_str()).x, float(room)) << shown;
      ASSERT_GE(shown.size(), 5u);
      ASSERT_EQ(shown.substr(shown.size() - 5), "... *");
      const std::string kept = shown.substr(0, shown.size() - 5);
      EXPECT_EQ(kept, name.substr(0, kept.size()));
      EXPECT_EQ(kept.size() % 2, 0u) << room << " pixels: " << kept.size() << " bytes kept";
      ++cut;
    }
  };
  o.frame(-1000, -1000, false);
  EXPECT_EQ(cut, 260);
}

PanelRect panel(const std::vector<PanelRect>& panels, const char* name) {
  for (const PanelRect& p : panels)
    if (std::string(p.name) == name) return p;
  ADD_FAILURE() << "no panel " << name;
  return {};
}

// Issue 21: the first edit's "(edited, not saved)", a long status, an edit's error and the disk
// conflict's buttons each take a line that is always there, so no control moves (the panels are
// anchored at a corner: a line more or less would change their height).
TEST(OverlayPanels, MessagesComeAndGoWithoutMovingAnyControl) {
  HeadlessOverlay o;
  o.frame(-1000, -1000, false);
  const auto heights = [&] {
    o.frame(-1000, -1000, false);
    const std::vector<PanelRect> p = o.frame(-1000, -1000, false);
    return std::pair{panel(p, "keyframes").height, panel(p, "timeline").height};
  };
  const auto clean = heights();
  qs::app::KeyRow r = o.keys().rows()[1];
  r.translation.x = 5.0f;
  ASSERT_TRUE(o.keys().edit(1, r));
  ASSERT_TRUE(o.keys().dirty());
  EXPECT_EQ(heights(), clean) << "(edited, not saved) moved the controls";
  o.state.status = std::string(400, 'x') + " saved somewhere with a very long name";
  EXPECT_EQ(heights(), clean) << "a long status moved the controls";
  r.time = 0.0f;  // == key 0's time: an error line
  EXPECT_FALSE(o.keys().edit(1, r));
  ASSERT_FALSE(o.keys().error().empty());
  EXPECT_EQ(heights(), clean) << "the edit's error moved the controls";
  o.state.disk_conflict = true;
  EXPECT_EQ(heights(), clean) << "Reload / Keep mine moved the controls";
  o.state.status.clear();
  o.state.disk_conflict = false;
  ASSERT_TRUE(o.keys().undo());
  ASSERT_TRUE(o.keys().undo());
  EXPECT_FALSE(o.keys().dirty());
  EXPECT_EQ(heights(), clean);
}

// The script's focus= opens the editor on that key and its field becomes a text entry (as Ctrl+click).
TEST(OverlayPanels, FocusRequestOpensTheFieldsTextEntry) {
  HeadlessOverlay o;
  o.frame(-1000, -1000, false);
  o.state.focus_request = qs::app::FieldRequest{1, qs::app::KeyField::kDegrees, 0.0f};
  o.frame(-1000, -1000, false);
  EXPECT_FALSE(o.state.focus_request.has_value());  // taken by the degrees field
  EXPECT_EQ(o.state.selected_key, 1);
  EXPECT_FALSE(ImGui::GetIO().WantTextInput);
  for (int i = 0; i < 3; ++i) o.frame(-1000, -1000, false);  // focused, then the entry starts
  EXPECT_TRUE(ImGui::GetIO().WantTextInput);
  o.state.focus_request = qs::app::FieldRequest{9, qs::app::KeyField::kTime, 0.0f};  // no such key
  o.frame(-1000, -1000, false);
  EXPECT_FALSE(o.state.focus_request.has_value());
  EXPECT_EQ(o.state.status, "focus: there is no key 9");
}

// The unsaved-edits prompt is an ImGui modal that follows the quit state, and Esc closes it (as Cancel)
// or any other popup.
TEST(OverlayPanels, ThePromptFollowsTheQuitStateAndEscClosesPopups) {
  HeadlessOverlay o;
  o.state.unsaved_edits = true;
  qs::app::request_quit(o.state, qs::app::ExitReason::kQuit);
  o.frame(-1000, -1000, false);
  EXPECT_TRUE(o.state.quit.shown);
  EXPECT_TRUE(o.state.popup_open);
  o.frame(-1000, -1000, false);
  EXPECT_TRUE(ImGui::GetIO().WantCaptureKeyboard);  // modal: the other keys do not reach the window
  qs::app::escape(o.state);                         // Cancel
  o.frame(-1000, -1000, false);
  o.frame(-1000, -1000, false);
  EXPECT_FALSE(o.state.quit.shown);
  EXPECT_FALSE(o.state.popup_open);
  EXPECT_FALSE(o.state.want_quit);
  // Another popup (as the ? help): Esc closes it, and only the next Esc quits.
  bool open_help = true;
  o.extra = [&] {
    if (open_help) ImGui::OpenPopup("help");
    open_help = false;
    if (ImGui::BeginPopup("help")) {
      ImGui::TextUnformatted("keys");
      ImGui::EndPopup();
    }
  };
  o.frame(-1000, -1000, false);
  ASSERT_TRUE(o.state.popup_open);
  qs::app::escape(o.state);
  EXPECT_TRUE(o.state.want_close_popups);
  o.frame(-1000, -1000, false);
  EXPECT_FALSE(o.state.popup_open);
  EXPECT_FALSE(o.state.quit.prompt);
  o.state.unsaved_edits = false;
  qs::app::escape(o.state);
  EXPECT_TRUE(o.state.want_quit);
}

}  // namespace

namespace {

PanelRect panel_named(const std::vector<PanelRect>& panels, const char* name) {
  for (const PanelRect& p : panels)
    if (std::string(p.name) == name) return p;
  ADD_FAILURE() << "no panel " << name;
  return {};
}

TEST(OverlayPanels, LabPanelSitsInTheColumnAndAClickOnThePlotSeeks) {
  HeadlessOverlay o;
  const qs::app::LabCurves curves = qs::app::compute_lab_curves(o.keys().clip());
  o.lab = &curves;
  o.column = qs::app::compare_layout(800, 600, true).column;
  o.state.compare = true;
  qs::app::follow_clip(o.state, o.keys().clip());  // 0 to 2 s
  o.frame(-1000, -1000, false);
  const std::vector<PanelRect> panels = o.frame(-1000, -1000, false);
  const PanelRect lab = panel_named(panels, "lab");
  for (const char* name : {"lab", "stats", "keyframes"}) {  // all inside the column, none over the grid
    const PanelRect p = panel_named(panels, name);
    EXPECT_GE(p.x, 520.0f) << name;
    EXPECT_LE(p.x + p.width, 800.0f) << name;
  }
  // The plot is under the clip menu and the two rows of checkboxes: click on it at two places, each
  // seeks to the time under the pointer (later to the right); the methods stay as they were.
  const float y = lab.y + 120.0f;
  o.click(lab.x + 80.0f, y);
  const float left = o.state.clock.time();
  o.click(lab.x + 220.0f, y);
  const float right = o.state.clock.time();
  EXPECT_GT(left, 0.0f);
  EXPECT_GT(right, left + 0.5f);
  EXPECT_LT(right, 2.0f);
  EXPECT_EQ(o.state.compare_methods.size(), 6u);
}

}  // namespace
