// The window's --report JSON: read back with the project's JSON reader (io::json, not the code under
// test), every field present with the values put in, strings escaped, absent values as null.
#include <optional>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "app/core/window_report.h"
#include "io/json.h"

namespace {

using qs::app::WindowReport;
namespace json = qs::io::json;

json::Value field(const json::Value object, const char* key) {
  const std::optional<json::Member> m = object.find(key);
  if (!m) throw std::runtime_error(std::string("missing field ") + key);
  return m->value;
}

// The parsed report: the Document refers to its text, so both live here.
struct Parsed {
  std::string text;
  json::Document doc;
  json::Value root() const { return doc.root(); }
};

Parsed parse_report(const WindowReport& r) {
  std::string text = qs::app::to_json(r);
  json::ParseResult p = json::parse(text);
  if (!p.document) throw std::runtime_error("not JSON: " + p.error->message + "\n" + text);
  return Parsed{std::move(text), std::move(*p.document)};
}

TEST(WindowReport, ASnapshotHasEveryFieldWithNullsForWhatIsNotKnownYet) {
  const Parsed report = parse_report(WindowReport{});
  const json::Value v = report.root();
  ASSERT_TRUE(v.is(json::Type::Object));
  EXPECT_FALSE(field(v, "complete").boolean());
  EXPECT_TRUE(field(v, "exit_code").is(json::Type::Null));
  EXPECT_TRUE(field(v, "validation_messages").is(json::Type::Null));
  for (const char* list : {"swapchain_recreations", "minimised_episodes", "reloads", "rejections",
                           "screenshots", "msaa_changes"})
    EXPECT_TRUE(field(v, list).is(json::Type::Array) && field(v, list).items().empty()) << list;
  EXPECT_EQ(field(v, "frames_presented").number(), 0.0);
  EXPECT_TRUE(field(v, "static_cache").boolean());
  EXPECT_EQ(field(field(v, "frame_time"), "frames").number(), 0.0);
}

// The --report help names every top-level field the report writes, in its order: each name of
// to_json's object appears in report_fields_help() after the one before it.
TEST(WindowReport, TheHelpListsEveryFieldInOrder) {
  const Parsed report = parse_report(WindowReport{});
  const std::string help = qs::app::report_fields_help();
  std::size_t at = 0, fields = 0;
  for (const json::Member& m : report.root().members()) {
    const std::string name = m.key.text();
    const std::size_t found = help.find(name, at);
    ASSERT_NE(found, std::string::npos) << name << " not in the help (after offset " << at << "): " << help;
    at = found + name.size();
    ++fields;
  }
  EXPECT_EQ(fields, 30u);  // a new field: add it to report_fields_help() too
}

TEST(WindowReport, CarriesTheValuesPutIn) {
  WindowReport r;
  r.complete = true;
  r.exit_code = 1;
  r.frames_presented = 60;
  r.swapchain_recreations = {{800, 600}, {640, 480}};
  r.minimised_waits = 7;
  r.minimised_episodes = {3, 4};
  r.validation_messages = 0;
  r.animation_time = 2.5;
  r.final_size = {640, 480};
  r.msaa_changes = {{4, 4}, {1, 1}};
  r.screenshots = {{"shot.png", {640, 480}, false}};
  r.reloads = {{10, 1.25, 3, {}}};
  qs::io::Diagnostic d;
  d.file = "dir/keys.json";
  d.line = 6;
  d.column = 14;
  d.path = "keyframes[1].time";
  d.message = "expected a number";
  r.rejections = {{20, 1.5, 3, {d}}};
  r.static_cache = false;
  r.interactive = false;
  r.frame_time = {120, 31.5};
  r.frame_time_still = {100, 12.25};
  r.frame_time_moving = {20, 40.75};
  r.scene_frames = {90, 2, 28, 19};
  const Parsed report = parse_report(r);
  const json::Value v = report.root();
  EXPECT_TRUE(field(v, "complete").boolean());
  EXPECT_EQ(field(v, "exit_code").number(), 1.0);
  EXPECT_EQ(field(v, "frames_presented").number(), 60.0);
  const json::Value sizes = field(v, "swapchain_recreations");
  ASSERT_EQ(sizes.size(), 2u);
  EXPECT_EQ(field(sizes.item(1), "width").number(), 640.0);
  EXPECT_EQ(field(sizes.item(1), "height").number(), 480.0);
  EXPECT_EQ(field(v, "minimised_waits").number(), 7.0);
  EXPECT_EQ(field(v, "minimised_episodes").item(1).number(), 4.0);
  EXPECT_EQ(field(v, "validation_messages").number(), 0.0);
  EXPECT_EQ(field(v, "animation_time").number(), 2.5);
  EXPECT_EQ(field(field(v, "final_size"), "width").number(), 640.0);
  EXPECT_EQ(field(field(v, "msaa_changes").item(0), "samples").number(), 4.0);
  const json::Value shot = field(v, "screenshots").item(0);
  EXPECT_EQ(field(shot, "path").text(), "shot.png");
  EXPECT_FALSE(field(shot, "overlay").boolean());
  EXPECT_EQ(field(field(v, "reloads").item(0), "keys").number(), 3.0);
  EXPECT_TRUE(field(field(v, "reloads").item(0), "errors").items().empty());
  const json::Value rejection = field(v, "rejections").item(0);
  EXPECT_EQ(field(rejection, "frame").number(), 20.0);
  EXPECT_EQ(field(rejection, "animation_time").number(), 1.5);
  const json::Value error = field(rejection, "errors").item(0);
  EXPECT_EQ(field(error, "file").text(), "dir/keys.json");
  EXPECT_EQ(field(error, "line").number(), 6.0);
  EXPECT_EQ(field(error, "column").number(), 14.0);
  EXPECT_EQ(field(error, "path").text(), "keyframes[1].time");
  EXPECT_EQ(field(error, "message").text(), "expected a number");
  EXPECT_FALSE(field(v, "static_cache").boolean());
  EXPECT_FALSE(field(v, "interactive").boolean());
  EXPECT_EQ(field(field(v, "frame_time"), "frames").number(), 120.0);
  EXPECT_EQ(field(field(v, "frame_time"), "median_ms").number(), 31.5);
  EXPECT_EQ(field(field(v, "frame_time_still_camera"), "frames").number(), 100.0);
  EXPECT_EQ(field(field(v, "frame_time_still_camera"), "median_ms").number(), 12.25);
  EXPECT_EQ(field(field(v, "frame_time_moving_camera"), "frames").number(), 20.0);
  EXPECT_EQ(field(field(v, "frame_time_moving_camera"), "median_ms").number(), 40.75);
  const json::Value scene = field(v, "scene_frames");
  EXPECT_EQ(field(scene, "cached").number(), 90.0);
  EXPECT_EQ(field(scene, "static_redrawn").number(), 2.0);
  EXPECT_EQ(field(scene, "direct").number(), 28.0);
  EXPECT_EQ(field(scene, "trilinear").number(), 19.0);
}

TEST(WindowReport, CarriesTheIdleFigures) {
  WindowReport r;
  r.idle = {37, 0.25, 10.5, 0.125, 0.75};
  const Parsed report = parse_report(r);
  const json::Value idle = field(report.root(), "idle");
  EXPECT_EQ(field(idle, "frames_skipped").number(), 37.0);
  EXPECT_EQ(field(idle, "cpu_seconds").number(), 0.25);
  EXPECT_EQ(field(idle, "wall_seconds").number(), 10.5);
  EXPECT_EQ(field(idle, "first_frame_cpu_seconds").number(), 0.125);
  EXPECT_EQ(field(idle, "first_frame_wall_seconds").number(), 0.75);
}

TEST(WindowReport, CarriesTheEditorsExitFields) {
  const Parsed running = parse_report(WindowReport{});
  EXPECT_TRUE(field(running.root(), "exit_reason").is(json::Type::Null));  // not ended yet
  EXPECT_FALSE(field(running.root(), "unsaved_edits").boolean());
  WindowReport r;
  r.exit_reason = "quit-after";
  r.unsaved_edits = true;
  r.prompts = 2;
  r.undo = {104, 7, 3};
  const Parsed report = parse_report(r);
  const json::Value v = report.root();
  EXPECT_EQ(field(v, "exit_reason").text(), "quit-after");
  EXPECT_TRUE(field(v, "unsaved_edits").boolean());
  EXPECT_EQ(field(v, "prompts").number(), 2.0);
  const json::Value undo = field(v, "undo");
  EXPECT_EQ(field(undo, "depth").number(), 104.0);
  EXPECT_EQ(field(undo, "undone").number(), 7.0);
  EXPECT_EQ(field(undo, "redone").number(), 3.0);
}

TEST(WindowReport, CarriesTheOverlayPanels) {
  WindowReport r;
  r.overlay_viewport = {640, 400};
  r.panels = {{"timeline", 0, 365, 640, 35}, {"keyframes", 442, 6, 192, 210.5}};
  const Parsed report = parse_report(r);
  const json::Value v = report.root();
  const json::Value o = field(v, "overlay");
  EXPECT_EQ(field(field(o, "viewport"), "height").number(), 400.0);
  const json::Value panels = field(o, "panels");
  ASSERT_EQ(panels.size(), 2u);
  EXPECT_EQ(field(panels.item(1), "name").text(), "keyframes");
  EXPECT_EQ(field(panels.item(1), "x").number(), 442.0);
  EXPECT_EQ(field(panels.item(1), "height").number(), 210.5);
  EXPECT_EQ(field(panels.item(0), "y").number(), 365.0);
}

TEST(WindowReport, EscapesStrings) {
  WindowReport r;
  const std::string odd = "a \"quoted\" back\\slash\nnew line\ttab \x01 \xc3\xa9";
  r.screenshots = {{odd, {1, 1}, true}};
  const Parsed report = parse_report(r);
  const json::Value v = report.root();
  EXPECT_EQ(field(field(v, "screenshots").item(0), "path").text(), odd);
}

TEST(WindowReport, TimesReadBackExactly) {
  WindowReport r;
  r.animation_time = static_cast<double>(0.1f);
  EXPECT_EQ(static_cast<float>(field(parse_report(r).root(), "animation_time").number()), 0.1f);
}

}  // namespace
