// Which frame the window captures, and into which file (app/core/capture_controller.h): the final
// screenshots on the last frame of --frames or of a quit, once; F12 on the next frame; the overlay
// screenshot's extra frame when both options are given.
#include <ctime>
#include <optional>
#include <regex>
#include <string>

#include <gtest/gtest.h>

#include "app/core/capture_controller.h"

namespace {

using qs::app::CaptureController;
using qs::app::CaptureRequest;

CaptureController controller(long long frames, const std::string& shot, const std::string& shown) {
  return CaptureController(frames, shot, shown,
                           [n = 0]() mutable { return "f12-" + std::to_string(++n) + ".png"; });
}

void expect_request(const std::optional<CaptureRequest>& r, const std::string& path, bool overlay,
                    bool user) {
  ASSERT_TRUE(r.has_value());
  EXPECT_EQ(r->path, path);
  EXPECT_EQ(r->overlay, overlay);
  EXPECT_EQ(r->user, user);
}

TEST(CaptureController, RunOverAtFramesOrQuit) {
  const CaptureController c = controller(10, "", "");
  EXPECT_FALSE(c.run_over(9, false));
  EXPECT_TRUE(c.run_over(10, false));
  EXPECT_TRUE(c.run_over(3, true));
  const CaptureController unlimited = controller(0, "", "");
  EXPECT_FALSE(unlimited.run_over(1000000, false));
  EXPECT_TRUE(unlimited.run_over(0, true));
}

TEST(CaptureController, FinalScreenshotOnTheLastFrameOnce) {
  CaptureController c = controller(10, "a.png", "");
  bool f12 = false;
  EXPECT_FALSE(c.before_frame(8, false, f12));  // frame 9 of 10
  expect_request(c.before_frame(9, false, f12), "a.png", false, false);
  EXPECT_FALSE(c.before_frame(9, false, f12));  // that frame was not presented: asked for already
  EXPECT_FALSE(c.after_last_frame());           // no overlay screenshot asked for
}

TEST(CaptureController, QuittingTakesTheFinalScreenshot) {
  CaptureController c = controller(0, "", "shown.png");
  bool f12 = false;
  EXPECT_FALSE(c.before_frame(500, false, f12));
  expect_request(c.before_frame(501, true, f12), "shown.png", true, false);
  EXPECT_FALSE(c.after_last_frame());  // the overlay screenshot was the final one
}

TEST(CaptureController, BothScreenshotsTakeTwoFrames) {
  CaptureController c = controller(5, "scene.png", "shown.png");
  bool f12 = false;
  expect_request(c.before_frame(4, false, f12), "scene.png", false, false);
  expect_request(c.after_last_frame(), "shown.png", true, false);
}

TEST(CaptureController, F12OnTheNextFrameWithNumberedNames) {
  CaptureController c = controller(0, "", "");
  bool f12 = true;
  expect_request(c.before_frame(3, false, f12), "f12-1.png", false, true);
  EXPECT_FALSE(f12);
  EXPECT_FALSE(c.before_frame(4, false, f12));
  f12 = true;
  expect_request(c.before_frame(5, false, f12), "f12-2.png", false, true);
  f12 = true;
  expect_request(c.before_frame(6, true, f12), "f12-3.png", false, true);  // quitting, no final asked
}

TEST(CaptureController, TheFinalScreenshotComesFirstAndF12Waits) {
  CaptureController c = controller(10, "a.png", "");
  bool f12 = true;
  expect_request(c.before_frame(9, false, f12), "a.png", false, false);
  EXPECT_TRUE(f12);  // still wanted: one capture per frame
  expect_request(c.before_frame(9, false, f12), "f12-1.png", false, true);
  EXPECT_FALSE(f12);
}

TEST(CaptureController, DefaultNamesAreTimestampedAndNumbered) {
  EXPECT_TRUE(std::regex_match(qs::app::screenshot_name(std::time(nullptr), 7),
                               std::regex(R"(quatskull-\d{8}-\d{6}-7\.png)")));
  CaptureController c(0, "", "");
  bool f12 = true;
  const auto first = c.before_frame(0, false, f12);
  f12 = true;
  const auto second = c.before_frame(1, false, f12);
  ASSERT_TRUE(first && second);
  EXPECT_TRUE(std::regex_match(first->path, std::regex(R"(quatskull-\d{8}-\d{6}-1\.png)"))) << first->path;
  EXPECT_TRUE(std::regex_match(second->path, std::regex(R"(quatskull-\d{8}-\d{6}-2\.png)"))) << second->path;
}

}  // namespace
