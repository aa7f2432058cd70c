// Issue 21's lab pieces without a window: the bundled demonstration clips (their names, the files in
// assets/animations, and that pitch.json really makes euler misbehave), F:clip=NAME in the script hook,
// the Clips menu's prompt over unsaved edits and the N key's order, LiveKeyframes::open, compare mode's
// layout (the grid beside the panels' column), the plot's tick steps and the report's "layout".
#include <cmath>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

#include <gtest/gtest.h>

#include "anim/compare.h"
#include "app/core/bundled_clips.h"
#include "app/core/camera.h"
#include "app/core/clip_menu.h"
#include "app/core/compare_layout.h"
#include "app/core/key_actions.h"
#include "app/core/lab_curves.h"
#include "app/core/live_keyframes.h"
#include "app/core/paths.h"
#include "app/core/quit_prompt.h"
#include "app/core/scene_assets.h"
#include "app/core/script_runner.h"
#include "app/core/window_report.h"
#include "app/core/window_script.h"
#include "app/core/window_state.h"
#include "io/keyframes_json.h"
#include "math/quat.h"
#include "support/files.h"
#include "support/keyframe_texts.h"

namespace {

namespace fs = std::filesystem;
using qs::app::BundledClip;
using qs::render::CellRect;

const fs::path kSourceClips = fs::path(QS_SOURCE_ASSETS) / "animations";

TEST(BundledClips, NamesAndFilesAreFound) {
  ASSERT_EQ(qs::app::bundled_clips().size(), 4u);
  EXPECT_STREQ(qs::app::bundled_clips()[0].name, "skull");  // the default clip first
  EXPECT_EQ(qs::app::bundled_clips()[0].model, nullptr);    // the skull's clip: the skull
  EXPECT_STREQ(qs::app::find_bundled_clip("twist")->model, "models/twist_rig.glb");
  EXPECT_STREQ(qs::app::find_bundled_clip("turns")->name, "turns");
  EXPECT_STREQ(qs::app::find_bundled_clip("pitch.json")->name, "pitch");
  EXPECT_FALSE(qs::app::find_bundled_clip("nosuch"));
  EXPECT_FALSE(qs::app::find_bundled_clip("turns.jso"));
  EXPECT_FALSE(qs::app::find_bundled_clip(".json"));
  EXPECT_EQ(qs::app::bundled_clip_path("turns"), qs::app::asset_path("animations/turns.json"));
  EXPECT_EQ(qs::app::user_copy_of(*qs::app::find_bundled_clip("pitch")).filename(), "pitch.json");
  EXPECT_EQ(qs::app::user_copy_of(*qs::app::find_bundled_clip("skull")), qs::app::user_keyframes_copy());
}

TEST(BundledClips, KeyframesOptionFindsABareNameOnlyWhenNoSuchFileIsHere) {
  EXPECT_EQ(qs::app::keyframes_path("turns"), qs::app::bundled_clip_path("turns"));
  EXPECT_EQ(qs::app::keyframes_path("pitch.json"), qs::app::bundled_clip_path("pitch"));
  EXPECT_EQ(qs::app::keyframes_path("dir/turns.json"), fs::path("dir/turns.json"));  // a path stays a path
  EXPECT_EQ(qs::app::keyframes_path("mine.json"), fs::path("mine.json"));
  const qs::test::ScratchDir dir("bundled_cwd");
  const fs::path old = fs::current_path();
  fs::current_path(dir.path());
  dir.write("turns.json", qs::test::kTwoKeysJson);
  EXPECT_EQ(qs::app::keyframes_path("turns.json"), fs::path("turns.json"));  // the user's own file wins
  fs::current_path(old);
}

// --animation and --node that chose inside the start's keyframes file do not follow the window to
// another clip (the twist rig refused a glTF keyframes file's animation name); a --model's stay.
TEST(BundledClips, AClipOpenedInTheWindowDropsOnlyTheStartKeyframesSelection) {
  qs::app::SceneCliOptions gltf;
  gltf.keyframes = "walk.glb";
  gltf.animation = "Run";
  gltf.node = "Hips";
  const qs::app::SceneCliOptions twist = qs::app::options_for_clip(gltf, "/data/animations/twist.json");
  EXPECT_EQ(twist.keyframes, "/data/animations/twist.json");
  EXPECT_EQ(twist.animation, "");
  EXPECT_EQ(twist.node, "");
  EXPECT_EQ(qs::app::options_for_clip(gltf, "walk.glb").animation, "Run");  // the same file: still its own

  qs::app::SceneCliOptions m3d;
  m3d.keyframes = "soldier.m3d";
  m3d.animation = "Take1";
  EXPECT_EQ(qs::app::options_for_clip(m3d, "turns.json").animation, "");

  qs::app::SceneCliOptions model;  // keyframes JSON: --animation chose in --model
  model.model = "rig.glb";
  model.animation = "walk";
  const qs::app::SceneCliOptions turns = qs::app::options_for_clip(model, "turns.json");
  EXPECT_EQ(turns.animation, "walk");
  EXPECT_EQ(turns.model, "rig.glb");
}

TEST(BundledClips, EveryFileIsValid) {
  for (const BundledClip& c : qs::app::bundled_clips()) {
    const qs::io::LoadResult r = qs::io::load_keyframes(kSourceClips / (std::string(c.name) + ".json"));
    ASSERT_TRUE(r.ok()) << c.name << ": " << (r.diagnostics.empty() ? "" : r.diagnostics[0].to_string());
    EXPECT_TRUE(r.diagnostics.empty()) << c.name << ": " << r.diagnostics[0].to_string();
  }
}

// The angle in degrees between two rotations.
float degrees_between(qs::math::Quat a, qs::math::Quat b) {
  return 2.0f * std::acos(std::min(1.0f, std::abs(qs::math::dot(a, b)))) * 57.29578f;
}

TEST(BundledClips, PitchMakesEulerRollTheSkullWhereSlerpOnlyNods) {
  const qs::io::LoadResult r = qs::io::load_keyframes(kSourceClips / "pitch.json");
  ASSERT_TRUE(r.ok());
  using qs::anim::Method;
  // Mid-segment, every key a rotation about x: slerp stays a rotation about x; euler's keys at +-120 deg
  // are (roll 180, pitch +-60, yaw 180), so its yaw and roll swing half a turn through +-90 deg of pitch.
  // Measured: 30 deg off slerp's pose at t = 3 (60 -> 120 deg), 67 at t = 5 (120 -> 0), 180 at t = 9
  // (-60 -> -120: upside down) and 165 at t = 11 (docs/interpolation.md).
  const std::pair<float, float> min_off[] = {{3.0f, 25.0f}, {5.0f, 60.0f}, {9.0f, 170.0f}, {11.0f, 150.0f}};
  for (const auto& [t, off] : min_off) {
    const qs::math::Quat s = qs::anim::rotation_quat_with(*r.clip, Method::Slerp, t);
    EXPECT_NEAR(std::hypot(s.x, s.w), 1.0f, 1e-5f) << t;  // about x only
    EXPECT_GT(degrees_between(s, qs::anim::rotation_quat_with(*r.clip, Method::Euler, t)), off) << t;
  }
  // Before the first crossing (0 -> 60 deg) euler agrees with slerp.
  EXPECT_LT(degrees_between(qs::anim::rotation_quat_with(*r.clip, Method::Slerp, 1.0f),
                            qs::anim::rotation_quat_with(*r.clip, Method::Euler, 1.0f)),
            0.1f);  // float acos near 1
}

TEST(BundledClips, ScriptStepNamesABundledClip) {
  const std::vector<qs::app::ScriptStep> steps = qs::app::parse_script("3:clip=turns.json,4:clip=pitch");
  ASSERT_EQ(steps.size(), 2u);
  EXPECT_EQ(steps[0].kind, qs::app::ScriptStep::Kind::kClip);
  EXPECT_EQ(steps[0].clip, "turns");
  EXPECT_EQ(steps[1].clip, "pitch");
  try {
    qs::app::parse_script("3:clip=nosuch");
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(
        e.what(),
        "--script-window: unknown clip 'nosuch' in '3:clip=nosuch' (bundled: skull, turns, pitch, twist)");
  }
}

struct NoTarget final : qs::app::ScriptTarget {
  void resize(int, int) override {}
  void iconify() override {}
  void restore() override {}
  void press(qs::app::Key) override {}
  void focus(const qs::app::FieldRequest&) override {}
  void edit(const qs::app::FieldRequest&) override {}
  void answer(qs::app::PromptAnswer) override {}
  void close() override {}
};

TEST(BundledClips, ScriptRunnerHandsTheClipOverOnce) {
  qs::app::ScriptRunner runner(qs::app::parse_script("3:clip=pitch"), nullptr);
  NoTarget target;
  runner.run_due(2, {}, target);
  EXPECT_FALSE(runner.take_clip());
  runner.run_due(3, {}, target);
  EXPECT_EQ(runner.take_clip(), std::optional<std::string>("pitch"));
  EXPECT_FALSE(runner.take_clip());
  EXPECT_TRUE(runner.finished());
}

TEST(ClipMenu, AsksBeforeOpeningOverUnsavedEditsAndIgnoresOtherNames) {
  using qs::app::PromptAnswer;
  const qs::test::ScratchDir dir("clip_menu");
  qs::app::LiveKeyframes keys(dir.write("mine.json", qs::test::kTwoKeysJson), nullptr);
  qs::app::WindowState s;
  s.want_clip = "nosuch";
  EXPECT_FALSE(qs::app::open_requested_clip(keys, s));
  EXPECT_TRUE(s.want_clip.empty());
  EXPECT_TRUE(s.status.empty());
  qs::app::KeyRow row = keys.rows()[0];
  row.degrees += 10.0f;
  ASSERT_TRUE(keys.edit(0, row));
  s.want_clip = "turns";
  EXPECT_FALSE(qs::app::open_requested_clip(keys, s));
  EXPECT_TRUE(s.quit.prompt);  // Save / Discard / Cancel, as before quitting
  EXPECT_EQ(s.quit.clip, "turns");
  EXPECT_EQ(s.quit.prompts, 1u);
  s.want_next_clip = true;  // N while the prompt shows: no second prompt
  EXPECT_FALSE(qs::app::open_requested_clip(keys, s));
  EXPECT_EQ(s.quit.prompts, 1u);
  qs::app::answer_prompt(s, PromptAnswer::kCancel);
  EXPECT_EQ(s.status, "clip turns not opened: the edits are still unsaved");
  EXPECT_FALSE(s.quit.prompt);
  EXPECT_TRUE(s.want_clip.empty());
  EXPECT_EQ(keys.path().filename(), "mine.json");
  EXPECT_TRUE(keys.dirty());
  EXPECT_EQ(qs::app::current_clip_name(keys), "");
  // Save: the clip is asked for again once the edits are written, not when the save is refused.
  s.want_clip = "pitch";
  EXPECT_FALSE(qs::app::open_requested_clip(keys, s));
  qs::app::answer_prompt(s, PromptAnswer::kSave);
  EXPECT_TRUE(s.quit.save_then_quit);
  qs::app::quit_saved(s, false);
  EXPECT_TRUE(s.want_clip.empty());
  EXPECT_FALSE(s.want_quit);
  s.want_clip = "pitch";
  EXPECT_FALSE(qs::app::open_requested_clip(keys, s));
  qs::app::answer_prompt(s, PromptAnswer::kSave);
  qs::app::quit_saved(s, true);
  EXPECT_EQ(s.want_clip, "pitch");
  EXPECT_FALSE(s.want_quit);
  // Discard: asked for again, and then opened over the edits without a prompt (this test binary has no
  // installed clips, so the open itself fails and says so).
  s.want_clip = "turns";
  EXPECT_FALSE(qs::app::open_requested_clip(keys, s));
  EXPECT_EQ(s.quit.prompts, 4u);
  qs::app::answer_prompt(s, PromptAnswer::kDiscard);
  EXPECT_FALSE(s.want_quit);
  EXPECT_EQ(s.want_clip, "turns");
  EXPECT_FALSE(qs::app::open_requested_clip(keys, s));
  EXPECT_FALSE(s.quit.prompt);
  EXPECT_EQ(s.quit.prompts, 4u);
  EXPECT_EQ(s.status.rfind("clip turns not opened: ", 0), 0u) << s.status;
  EXPECT_FALSE(s.quit.discard_edits);  // for that one request only
}

TEST(ClipMenu, NextClipCyclesThroughTheBundledOnes) {
  EXPECT_EQ(qs::app::next_clip_name("skull"), "turns");
  EXPECT_EQ(qs::app::next_clip_name("turns"), "pitch");
  EXPECT_EQ(qs::app::next_clip_name("pitch"), "twist");
  EXPECT_EQ(qs::app::next_clip_name("twist"), "skull");
  EXPECT_EQ(qs::app::next_clip_name(""), "skull");  // an own file: the first one
  qs::app::WindowState s;
  qs::app::CameraController cam;
  qs::app::apply_key(qs::app::Key::kN, s, cam);
  EXPECT_TRUE(s.want_next_clip);
  EXPECT_TRUE(qs::app::editor_requests_pending(s));
}

TEST(LiveKeyframes, OpenPlaysAnotherFileOrKeepsTheClip) {
  const qs::test::ScratchDir dir("live_open");
  qs::app::LiveKeyframes keys(dir.write("mine.json", qs::test::kTwoKeysJson), nullptr);
  keys.set_save_path(dir.path() / "copy.json");
  const std::uint64_t generation = keys.generation();
  EXPECT_FALSE(keys.open(dir.write("bad.json", "{\"version\": 1}")));
  EXPECT_EQ(keys.path().filename(), "mine.json");
  EXPECT_EQ(keys.generation(), generation);
  EXPECT_NE(keys.error().find("bad.json"), std::string::npos) << keys.error();
  ASSERT_TRUE(keys.open(kSourceClips / "pitch.json"));
  EXPECT_EQ(keys.path(), kSourceClips / "pitch.json");
  EXPECT_EQ(keys.save_path(), keys.path());  // the caller sets the user copy (open_requested_clip)
  EXPECT_EQ(keys.clip().size(), 7u);
  EXPECT_EQ(keys.rows().size(), 7u);
  EXPECT_EQ(keys.rows()[2].degrees, 120.0f);  // the author's form
  EXPECT_GT(keys.generation(), generation);
  EXPECT_TRUE(keys.error().empty());
  EXPECT_FALSE(keys.dirty());
}

TEST(CompareLayout, TheGridLeavesTheLabAColumn) {
  qs::app::CompareLayout l = qs::app::compare_layout(640, 480, true);
  EXPECT_EQ((std::array{l.grid.x, l.grid.y, l.grid.width, l.grid.height}), (std::array{0u, 0u, 360u, 480u}));
  EXPECT_EQ((std::array{l.column.x, l.column.width, l.column.height}), (std::array{360u, 280u, 480u}));
  l = qs::app::compare_layout(1280, 720, true);
  EXPECT_EQ(l.column.width, 384u);  // 30 %
  EXPECT_EQ(l.grid.width, 896u);
  EXPECT_EQ(qs::app::compare_layout(2000, 1000, true).column.width, 420u);  // at most
  l = qs::app::compare_layout(800, 600, false);  // panels hidden: the whole window, as render --compare
  EXPECT_EQ((std::array{l.grid.width, l.grid.height, l.column.width}), (std::array{800u, 600u, 0u}));
  l = qs::app::compare_layout(480, 360, true);  // too narrow for a column
  EXPECT_EQ((std::array{l.grid.width, l.column.width}), (std::array{480u, 0u}));
}

TEST(CompareLayout, GridInAnAreaIsTheAreaSizedGridMoved) {
  const qs::render::GridLayout whole = qs::render::grid_layout(360, 480, 6);
  const qs::render::GridLayout moved = qs::render::grid_layout(CellRect{20, 10, 360, 480}, 6);
  ASSERT_EQ(moved.cells.size(), 6u);
  EXPECT_EQ(moved.columns, whole.columns);
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_EQ(moved.cells[i].x, whole.cells[i].x + 20);
    EXPECT_EQ(moved.cells[i].y, whole.cells[i].y + 10);
    EXPECT_EQ(moved.cells[i].width, whole.cells[i].width);
    EXPECT_EQ(moved.cells[i].height, whole.cells[i].height);
  }
}

TEST(LabCurves, TickStepsAreOneTwoFive) {
  EXPECT_FLOAT_EQ(qs::app::tick_step(8.0f, 5), 2.0f);
  EXPECT_FLOAT_EQ(qs::app::tick_step(8.0f, 8), 1.0f);
  EXPECT_FLOAT_EQ(qs::app::tick_step(4.4f, 4), 2.0f);
  EXPECT_FLOAT_EQ(qs::app::tick_step(1.0f, 4), 0.5f);
  EXPECT_FLOAT_EQ(qs::app::tick_step(12.0f, 2), 10.0f);
  EXPECT_FLOAT_EQ(qs::app::tick_step(0.0f, 4), 1.0f);
}

TEST(WindowReport, LayoutHasTheCellsTheGridAndTheShownPanels) {
  qs::app::WindowReport r;
  r.panels.push_back({"lab", 366, 99, 268, 317.5});
  qs::app::report_layout(r, CellRect{0, 0, 360, 480}, 2, true);
  const qs::render::GridLayout g = qs::render::grid_layout(360, 480, 2);
  ASSERT_EQ(r.layout_cells.size(), 2u);
  const std::string json = qs::app::to_json(r);
  const auto cell = [](const CellRect& c) {
    return "[" + std::to_string(c.x) + ", " + std::to_string(c.y) + ", " + std::to_string(c.width) + ", " +
           std::to_string(c.height) + "]";
  };
  const std::string want = "\"layout\": {\"cells\": [" + cell(g.cells[0]) + ", " + cell(g.cells[1]) +
                           "], \"grid\": [0, 0, 360, 480], \"panels\": {\"lab\": [366, 99, 268, 317.5]}}";
  EXPECT_NE(json.find(want), std::string::npos) << json;
  qs::app::report_layout(r, CellRect{}, 2, false);  // not in compare mode, panels hidden (Tab)
  EXPECT_NE(qs::app::to_json(r).find("\"layout\": {\"cells\": [], \"grid\": [0, 0, 0, 0], \"panels\": {}}"),
            std::string::npos);
}

}  // namespace
