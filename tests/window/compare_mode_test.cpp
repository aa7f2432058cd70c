// The interpolation lab's app pieces: --compare's method list, compare mode's state (C, the lab
// panel's checkboxes, R for the camera now), and the precomputed curves the overlay plots.
#include <cmath>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "anim/clip.h"
#include "app/core/compare_options.h"
#include "app/core/lab_curves.h"
#include "app/core/window_script.h"
#include "app/core/window_state.h"
#include "math/quat.h"

namespace {

using qs::anim::Method;
using qs::app::parse_method_list;

std::string error_of(const std::string& list) {
  try {
    parse_method_list(list);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(CompareOptions, ParsesInTheOrderGiven) {
  EXPECT_EQ(parse_method_list("slerp,nlerp,euler"),
            (std::vector<Method>{Method::Slerp, Method::Nlerp, Method::Euler}));
  EXPECT_EQ(parse_method_list("squad, matrix ,lerp"),
            (std::vector<Method>{Method::Squad, Method::Matrix, Method::Lerp}));
  EXPECT_EQ(parse_method_list("slerp,nlerp,lerp,euler,matrix,squad").size(), 6u);
}

TEST(CompareOptions, UnknownNameListsTheSix) {
  const std::string e = error_of("slerp,cubic");
  EXPECT_NE(e.find("unknown method 'cubic'"), std::string::npos) << e;
  EXPECT_NE(e.find("slerp, nlerp, lerp, euler, matrix, squad"), std::string::npos) << e;
  EXPECT_EQ(e.find("did you mean"), std::string::npos) << e;  // 'cubic' is near no method
  EXPECT_NE(error_of("nlerp,slurp").find("unknown method 'slurp' (did you mean 'slerp'?)"),
            std::string::npos);
  EXPECT_NE(error_of("Slerp").find("unknown method 'Slerp' (did you mean 'slerp'?)"), std::string::npos);
}

TEST(CompareOptions, DuplicatesAndEmptyListsAreRefused) {
  EXPECT_NE(error_of("slerp,nlerp,slerp").find("'slerp' is listed twice"), std::string::npos);
  EXPECT_NE(error_of("").find("no method given"), std::string::npos);
  EXPECT_NE(error_of("  ").find("no method given"), std::string::npos);
  EXPECT_NE(error_of("slerp,,nlerp").find("empty method name"), std::string::npos);
  EXPECT_NE(error_of("slerp,").find("empty method name"), std::string::npos);
  EXPECT_NE(error_of(",slerp").find("empty method name"), std::string::npos);
}

TEST(CompareMode, CTogglesAndCheckboxesChooseTheCells) {
  qs::app::WindowState s;
  EXPECT_FALSE(s.compare);
  EXPECT_EQ(s.compare_methods.size(), 6u);  // all six until the checkboxes say otherwise
  qs::app::toggle_compare(s);
  EXPECT_TRUE(s.compare);
  qs::app::set_compare_method(s, Method::Nlerp, false);
  qs::app::set_compare_method(s, Method::Lerp, false);
  EXPECT_FALSE(qs::app::compare_method_selected(s, Method::Nlerp));
  EXPECT_EQ(s.compare_methods,
            (std::vector<Method>{Method::Slerp, Method::Euler, Method::Matrix, Method::Squad}));
  qs::app::set_compare_method(s, Method::Nlerp, true);  // back on: appended, one cell more
  qs::app::set_compare_method(s, Method::Nlerp, true);  // twice on: still one cell
  EXPECT_EQ(s.compare_methods.back(), Method::Nlerp);
  EXPECT_EQ(s.compare_methods.size(), 5u);
  qs::app::toggle_compare(s);
  EXPECT_FALSE(s.compare);
}

TEST(CompareMode, TheLastMethodStays) {
  qs::app::WindowState s;
  s.compare_methods = {Method::Euler};
  qs::app::set_compare_method(s, Method::Euler, false);
  EXPECT_EQ(s.compare_methods, std::vector<Method>{Method::Euler});
  EXPECT_NE(s.status.find("only method"), std::string::npos) << s.status;
}

TEST(CompareMode, ScriptKnowsCAndR) {
  const auto steps = qs::app::parse_script("2:key=C,3:key=R");
  ASSERT_EQ(steps.size(), 2u);
  EXPECT_EQ(steps[0].key, qs::app::Key::kC);
  EXPECT_EQ(steps[1].key, qs::app::Key::kR);
}

TEST(LabCurves, EvenTimesOverTheWholeClipAndEveryMethod) {
  const qs::anim::Clip clip = qs::anim::default_clip();
  const qs::app::LabCurves c = qs::app::compute_lab_curves(clip, 81);
  ASSERT_EQ(c.times.size(), 81u);
  EXPECT_EQ(c.times.front(), clip.start_time());
  EXPECT_EQ(c.times.back(), clip.end_time());
  for (std::size_t i = 1; i < c.times.size(); ++i)
    EXPECT_NEAR(c.times[i] - c.times[i - 1], clip.duration() / 80.0f, 1e-5f);
  for (Method m : qs::anim::kAllMethods) {
    const qs::app::LabCurve& k = c.of(m);
    ASSERT_EQ(k.speed.size(), 81u);
    ASSERT_EQ(k.forward.size(), 81u);
    float top = 0.0f;
    for (std::size_t i = 0; i < 81; ++i) {
      EXPECT_EQ(k.speed[i], qs::anim::angular_speed(clip, m, c.times[i]));
      EXPECT_NEAR(glm::length(k.forward[i]), 1.0f, 1e-5f);
      top = std::max(top, k.speed[i]);
    }
    EXPECT_EQ(k.max_speed, top);
    EXPECT_GT(k.max_speed, 0.0f) << qs::anim::method_name(m);  // the skull turns in every method
  }
}

// What the plot is for: within a segment slerp turns at one speed and nlerp does not. One segment of 2 s
// from the identity to 160° about (1, 1, 0): the keys are Ω = 80° apart on the quaternion sphere, slerp
// turns at 160°/2 s = 1.3963 rad/s throughout, nlerp at sin Ω / ((1 + cos Ω)/2) = 1.6781 rad/s mid-segment
// and sin Ω = 0.9848 rad/s at the keys (d/du of atan2(u sin Ω, 1 − u + u cos Ω), doubled, per 2 s).
TEST(LabCurves, SlerpIsFlatWithinASegmentAndNlerpIsNot) {
  qs::anim::Keyframe a, b;
  b.time = 2.0f;
  b.rotation = qs::math::from_axis_angle({1.0f, 1.0f, 0.0f}, 160.0f * 3.14159265f / 180.0f);
  const qs::anim::Clip clip = qs::anim::Clip::build({a, b}, false);
  const qs::app::LabCurves c = qs::app::compute_lab_curves(clip, 201);  // 0.01 s apart
  const qs::app::LabCurve &slerp = c.of(Method::Slerp), &nlerp = c.of(Method::Nlerp);
  for (std::size_t i = 0; i < c.times.size(); ++i)
    EXPECT_NEAR(slerp.speed[i], 1.39626f, 1.4e-3f) << c.times[i];
  EXPECT_NEAR(nlerp.speed[100], 1.67812f, 1.7e-3f);  // t = 1
  EXPECT_NEAR(nlerp.max_speed, 1.67812f, 1.7e-3f);
  EXPECT_NEAR(nlerp.speed[0], 0.98481f, 1e-3f);
  EXPECT_NEAR(nlerp.speed[200], 0.98481f, 1e-3f);
}

// The window recomputes the curves only for a new clip generation (a reload or an edit), not per frame.
TEST(LabCurves, CacheRecomputesOnlyForANewGeneration) {
  qs::anim::Keyframe a, b, c;
  b.time = 2.0f;
  c.time = 6.0f;
  const qs::anim::Clip two_s = qs::anim::Clip::build({a, b}, false);
  const qs::anim::Clip six_s = qs::anim::Clip::build({a, c}, false);
  qs::app::LabCurvesCache cache;
  EXPECT_EQ(cache.get(two_s, 1).times.back(), 2.0f);
  EXPECT_EQ(cache.get(six_s, 1).times.back(), 2.0f);  // same generation: the curves computed before
  EXPECT_EQ(cache.get(six_s, 2).times.back(), 6.0f);
  EXPECT_EQ(cache.get(two_s, 1).times.back(), 2.0f);  // any other generation recomputes
  EXPECT_EQ(cache.get(two_s, 1).times.size(), qs::app::kLabSamples);
}

}  // namespace
