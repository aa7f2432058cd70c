// Every validation rule of the keyframes format, with the exact path and line:column it reports.
// Documents are laid out one key per line (key i on line i + 2, starting at column 1) so the
// expected positions can be counted by hand.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "io/keyframes_json.h"

namespace {

using qs::io::parse_keyframes;

// A valid key line; columns: "time" value at 10, "translation" value at 28 (its elements at 29, 32, 35),
// "scale" value at 48, "rotation" value at 63, its "quaternion" value at 78.
const std::string kKey0 =
    R"({"time": 0, "translation": [0, 0, 0], "scale": 1, "rotation": {"quaternion": [0, 0, 0, 1]}})";

std::string key(const std::string& time) {
  return R"({"time": )" + time +
         R"(, "translation": [0, 0, 0], "scale": 1, "rotation": {"quaternion": [0, 0, 0, 1]}})";
}

std::string doc(const std::vector<std::string>& keys) {
  std::string s = "{\"version\": 1, \"keyframes\": [\n";
  for (std::size_t i = 0; i < keys.size(); ++i) s += keys[i] + (i + 1 < keys.size() ? ",\n" : "\n");
  return s + "]}\n";
}

std::vector<std::string> messages(const std::string& text) {
  std::vector<std::string> out;
  for (const auto& d : parse_keyframes(text, "t.json").diagnostics) out.push_back(d.to_string());
  return out;
}

// Exactly one error, with this text, and no clip.
void expect_one(const std::string& text, const std::string& expected) {
  const auto r = parse_keyframes(text, "t.json");
  EXPECT_FALSE(r.clip.has_value()) << text;
  ASSERT_EQ(r.diagnostics.size(), 1u)
      << text << "\nfirst: " << (r.diagnostics.empty() ? "" : r.diagnostics[0].to_string());
  EXPECT_FALSE(r.diagnostics[0].warning);
  EXPECT_EQ(r.diagnostics[0].to_string(), expected) << text;
}

TEST(KeyframesErrors, ValidDocumentHasNoDiagnostics) {
  const auto r = parse_keyframes(doc({kKey0, key("1.5")}), "t.json");
  ASSERT_TRUE(r.clip.has_value());
  EXPECT_TRUE(r.diagnostics.empty());
  EXPECT_EQ(r.clip->size(), 2u);
  EXPECT_TRUE(r.clip->loop());  // "loop" defaults to true
  EXPECT_EQ(r.clip->keys()[1].time, 1.5f);
}

TEST(KeyframesErrors, SyntaxErrorHasPosition) {
  expect_one("{\"version\": 1,\n  \"keyframes\": [}", "t.json:2:17: expected a value, got character '}'");
}

TEST(KeyframesErrors, RootMustBeAnObject) {
  expect_one("[]", "t.json:1:1: must be an object, got an array");
}

TEST(KeyframesErrors, MissingTopLevelFields) {
  EXPECT_EQ(messages("{}"), (std::vector<std::string>{"t.json:1:1: missing required field 'version'",
                                                      "t.json:1:1: missing required field 'keyframes'"}));
}

TEST(KeyframesErrors, UnsupportedVersionStops) {
  expect_one(R"({"version": 2, "keyframes": 7, "x": 1})",
             "t.json:1:13: version: unsupported version 2 (this program reads version 1)");
  expect_one(R"({"version": 2, "keyframes": 7})",
             "t.json:1:13: version: unsupported version 2 (this program reads version 1)");
  expect_one(R"({"version": "1", "keyframes": [)" + kKey0 + "]}",
             "t.json:1:13: version: must be a number, got a string");
}

TEST(KeyframesErrors, WrongTypes) {
  expect_one(doc({key("\"0\"")}), "t.json:2:10: keyframes[0].time: must be a number, got a string");
  expect_one(R"({"version": 1, "loop": 1, "keyframes": [)" + kKey0 + "]}",
             "t.json:1:24: loop: must be true or false, got a number");
  expect_one(R"({"version": 1, "keyframes": {}})", "t.json:1:29: keyframes: must be an array, got an object");
  expect_one(doc({"[]"}), "t.json:2:1: keyframes[0]: must be an object, got an array");
  expect_one(doc({R"({"time": 0, "translation": 5, "scale": 1, "rotation": {"quaternion": [0, 0, 0, 1]}})"}),
             "t.json:2:28: keyframes[0].translation: must be an array [x, y, z], got a number");
  expect_one(
      doc({R"({"time": 0, "translation": [0, 0, 0], "scale": "big", "rotation": {"quaternion": [0, 0, 0, 1]}})"}),
      "t.json:2:48: keyframes[0].scale: must be a number or an array [x, y, z], got a string");
  expect_one(doc({R"({"time": 0, "translation": [0, 0, 0], "scale": 1, "rotation": [0, 0, 0, 1]})"}),
             "t.json:2:63: keyframes[0].rotation: must be an object, got an array");
  expect_one(
      doc({R"({"time": 0, "translation": [0, null, 0], "scale": 1, "rotation": {"quaternion": [0, 0, 0, 1]}})"}),
      "t.json:2:32: keyframes[0].translation[1]: must be a number, got null");
}

TEST(KeyframesErrors, MissingKeyFields) {
  EXPECT_EQ(messages(doc({R"({"time": 0})"})),
            (std::vector<std::string>{"t.json:2:1: keyframes[0]: missing required field 'translation'",
                                      "t.json:2:1: keyframes[0]: missing required field 'scale'",
                                      "t.json:2:1: keyframes[0]: missing required field 'rotation'"}));
  expect_one(doc({R"({"translation": [0, 0, 0], "scale": 1, "rotation": {"quaternion": [0, 0, 0, 1]}})"}),
             "t.json:2:1: keyframes[0]: missing required field 'time'");
  expect_one(doc({R"({"time": 0, "translation": [0, 0, 0], "scale": 1, "rotation": {"axis": [0, 1, 0]}})"}),
             "t.json:2:63: keyframes[0].rotation: missing required field 'degrees'");
}

TEST(KeyframesErrors, UnknownFieldsWithSuggestions) {
  expect_one(
      doc({R"({"time": 0, "tranlsation": [0, 0, 0], "translation": [0, 0, 0], "scale": 1, "rotation": {"quaternion": [0, 0, 0, 1]}})"}),
      "t.json:2:13: keyframes[0].tranlsation: unknown field (did you mean 'translation'?)");
  expect_one(
      doc({R"({"time": 0, "colour": 1, "translation": [0, 0, 0], "scale": 1, "rotation": {"quaternion": [0, 0, 0, 1]}})"}),
      "t.json:2:13: keyframes[0].colour: unknown field");
  expect_one(R"({"version": 1, "Loop": true, "keyframes": [)" + kKey0 + "]}",
             "t.json:1:16: Loop: unknown field (did you mean 'loop'?)");
  EXPECT_EQ(
      messages(doc(
          {R"({"time": 0, "translation": [0, 0, 0], "scale": 1, "rotation": {"quaternon": [0, 0, 0, 1]}})"})),
      (std::vector<std::string>{
          "t.json:2:64: keyframes[0].rotation.quaternon: unknown field (did you mean 'quaternion'?)",
          "t.json:2:63: keyframes[0].rotation: missing 'quaternion', or 'axis' and 'degrees'"}));
}

TEST(KeyframesErrors, DuplicateField) {
  expect_one(
      doc({R"({"time": 0, "time": 1, "translation": [0, 0, 0], "scale": 1, "rotation": {"quaternion": [0, 0, 0, 1]}})"}),
      "t.json:2:13: keyframes[0].time: duplicate field (first given at 2:2)");
}

TEST(KeyframesErrors, OutOfRangeNumbers) {
  expect_one(
      doc({key("1e999")}),
      "t.json:2:10: keyframes[0].time: 1e999 is out of range (a 32-bit float holds at most about 3.4e38)");
  expect_one(
      doc({key("1e39")}),
      "t.json:2:10: keyframes[0].time: 1e39 is out of range (a 32-bit float holds at most about 3.4e38)");
}

// Issue 11: ±3e38 translations passed `check` and interpolated to inf, so `pose` printed invalid JSON.
TEST(KeyframesErrors, ValuesThatWouldInterpolateToInfinity) {
  const std::string tr =
      R"({"time": 0, "translation": [3e38, 0, -3e38], "scale": 1, "rotation": {"quaternion": [0, 0, 0, 1]}})";
  EXPECT_EQ(
      messages(doc({tr, key("1")})),
      (std::vector<std::string>{
          "t.json:2:29: keyframes[0].translation[0]: 3e38 is too large (translation and scale components "
          "must be within ±8.50706e+37 so that interpolating between keys stays finite)",
          "t.json:2:38: keyframes[0].translation[2]: -3e38 is too large (translation and scale components "
          "must be within ±8.50706e+37 so that interpolating between keys stays finite)"}));
  const std::string sc =
      R"({"time": 0, "translation": [0, 0, 0], "scale": 2e38, "rotation": {"quaternion": [0, 0, 0, 1]}})";
  expect_one(doc({sc}),
             "t.json:2:48: keyframes[0].scale: 2e38 is too large (translation and scale components must be "
             "within ±8.50706e+37 so that interpolating between keys stays finite)");
  const std::string deg =
      R"({"time": 0, "translation": [0, 0, 0], "scale": 1, "rotation": {"axis": [0, 1, 0], "degrees": 3e38}})";
  expect_one(doc({deg}),
             "t.json:2:94: keyframes[0].rotation.degrees: 3e38 is too large (at most 1e+38 in magnitude)");
  // The largest accepted values load.
  const std::string max =
      R"({"time": 0, "translation": [8.5e37, 0, -8.5e37], "scale": [8.5e37, 1, 1], "rotation": {"quaternion": [0, 0, 0, 1]}})";
  EXPECT_TRUE(parse_keyframes(doc({max, key("1")}), "t.json").clip.has_value());
}

TEST(KeyframesErrors, VectorLengths) {
  expect_one(
      doc({R"({"time": 0, "translation": [0, 0], "scale": 1, "rotation": {"quaternion": [0, 0, 0, 1]}})"}),
      "t.json:2:28: keyframes[0].translation: must have 3 numbers [x, y, z], got 2");
  expect_one(
      doc({R"({"time": 0, "translation": [0, 0, 0], "scale": 1, "rotation": {"quaternion": [0, 0, 1]}})"}),
      "t.json:2:78: keyframes[0].rotation.quaternion: must have 4 numbers [x, y, z, w], got 3");
  expect_one(
      doc({R"({"time": 0, "translation": [0, 0, 0], "scale": [1, 1, 1, 1], "rotation": {"quaternion": [0, 0, 0, 1]}})"}),
      "t.json:2:48: keyframes[0].scale: must have 3 numbers [x, y, z], got 4");
}

TEST(KeyframesErrors, ZeroAxis) {
  expect_one(
      doc({R"({"time": 0, "translation": [0, 0, 0], "scale": 1, "rotation": {"axis": [0, 0, 0], "degrees": 5}})"}),
      "t.json:2:72: keyframes[0].rotation.axis: must not be the zero vector");
}

TEST(KeyframesErrors, Quaternions) {
  expect_one(
      doc({R"({"time": 0, "translation": [0, 0, 0], "scale": 1, "rotation": {"quaternion": [0, 0, 0, 0]}})"}),
      "t.json:2:78: keyframes[0].rotation.quaternion: must not be zero (a rotation quaternion has length 1)");
  expect_one(
      doc({R"({"time": 0, "translation": [0, 0, 0], "scale": 1, "rotation": {"quaternion": [0, 0, 0, 2]}})"}),
      "t.json:2:78: keyframes[0].rotation.quaternion: must have length 1, got 2 (normalize it, or give "
      "'axis' and 'degrees' instead)");
  expect_one(
      doc({R"({"time": 0, "translation": [0, 0, 0], "scale": 1, "rotation": {"quaternion": [0, 0, 0, 1.002]}})"}),
      "t.json:2:78: keyframes[0].rotation.quaternion: must have length 1, got 1.002 (normalize it, "
      "or give 'axis' and 'degrees' instead)");
}

TEST(KeyframesErrors, NearUnitQuaternionIsNormalizedWithAWarning) {
  const auto r = parse_keyframes(
      doc({R"({"time": 0, "translation": [0, 0, 0], "scale": 1, "rotation": {"quaternion": [0, 0.6, 0, 0.8004]}})"}),
      "t.json");
  ASSERT_TRUE(r.clip.has_value());
  ASSERT_EQ(r.diagnostics.size(), 1u);
  EXPECT_TRUE(r.diagnostics[0].warning);
  EXPECT_EQ(r.diagnostics[0].to_string(),
            "t.json:2:78: warning: keyframes[0].rotation.quaternion: has length 1.00032, not 1; normalized");
  const auto q = r.clip->keys()[0].rotation;
  EXPECT_NEAR(q.y, 0.6 / 1.00032008, 1e-6);
  EXPECT_NEAR(q.w, 0.8004 / 1.00032008, 1e-6);
}

TEST(KeyframesErrors, RotationForms) {
  expect_one(
      doc({R"({"time": 0, "translation": [0, 0, 0], "scale": 1, "rotation": {"quaternion": [0, 0, 0, 1], "axis": [0, 1, 0], "degrees": 3}})"}),
      "t.json:2:63: keyframes[0].rotation: give either 'quaternion' or 'axis' and 'degrees', not both");
  expect_one(doc({R"({"time": 0, "translation": [0, 0, 0], "scale": 1, "rotation": {}})"}),
             "t.json:2:63: keyframes[0].rotation: missing 'quaternion', or 'axis' and 'degrees'");
}

TEST(KeyframesErrors, Interpolation) {
  expect_one(
      doc({R"({"time": 0, "interpolation": "lienar", "translation": [0, 0, 0], "scale": 1, "rotation": {"quaternion": [0, 0, 0, 1]}})"}),
      "t.json:2:30: keyframes[0].interpolation: unknown interpolation 'lienar' (did you mean 'linear'?); "
      "expected 'linear', 'step' or 'cubic'");
  expect_one(
      doc({R"({"time": 0, "interpolation": "cubik", "translation": [0, 0, 0], "scale": 1, "rotation": {"quaternion": [0, 0, 0, 1]}})"}),
      "t.json:2:30: keyframes[0].interpolation: unknown interpolation 'cubik' (did you mean 'cubic'?); "
      "expected 'linear', 'step' or 'cubic'");
  expect_one(
      doc({R"({"time": 0, "interpolation": "CUBICSPLINE", "translation": [0, 0, 0], "scale": 1, "rotation": {"quaternion": [0, 0, 0, 1]}})"}),
      "t.json:2:30: keyframes[0].interpolation: unknown interpolation 'CUBICSPLINE' (glTF's CUBICSPLINE "
      "takes explicit tangents, which keyframes do not have: 'cubic' takes them from the neighbouring "
      "keys); expected 'linear', 'step' or 'cubic'");
  expect_one(
      doc({R"({"time": 0, "interpolation": 3, "translation": [0, 0, 0], "scale": 1, "rotation": {"quaternion": [0, 0, 0, 1]}})"}),
      "t.json:2:30: keyframes[0].interpolation: must be a string, got a number");
  const auto r = parse_keyframes(
      doc({R"({"time": 0, "interpolation": "step", "translation": [0, 0, 0], "scale": 1, "rotation": {"quaternion": [0, 0, 0, 1]}})"}),
      "t.json");
  ASSERT_TRUE(r.clip.has_value());
  EXPECT_EQ(r.clip->keys()[0].interpolation, qs::anim::Interpolation::Step);
}

TEST(KeyframesErrors, EmptyList) {
  expect_one(R"({"version": 1, "keyframes": []})",
             "t.json:1:29: keyframes: must not be empty (give at least one keyframe)");
}

TEST(KeyframesErrors, Times) {
  expect_one(doc({key("-1")}), "t.json:2:10: keyframes[0].time: must not be negative (got -1)");
  // The issue's example, verbatim.
  expect_one(doc({key("0"), key("4"), key("4")}),
             "t.json:4:10: keyframes[2].time: must be greater than keyframes[1].time (4 <= 4)");
  expect_one(doc({key("0"), key("3"), key("2.5")}),
             "t.json:4:10: keyframes[2].time: must be greater than keyframes[1].time (2.5 <= 3)");
  // Different decimals that are the same 32-bit float.
  expect_one(
      doc({key("1"), key("1.00000001")}),
      "t.json:3:10: keyframes[1].time: must be greater than keyframes[0].time (1.00000001 <= 1) at 32-bit "
      "float precision");
}

TEST(KeyframesErrors, Scales) {
  expect_one(
      doc({R"({"time": 0, "translation": [0, 0, 0], "scale": 0, "rotation": {"quaternion": [0, 0, 0, 1]}})"}),
      "t.json:2:48: keyframes[0].scale: must be greater than 0 (got 0)");
  expect_one(
      doc({R"({"time": 0, "translation": [0, 0, 0], "scale": -2, "rotation": {"quaternion": [0, 0, 0, 1]}})"}),
      "t.json:2:48: keyframes[0].scale: must be greater than 0 (got -2)");
  expect_one(
      doc({R"({"time": 0, "translation": [0, 0, 0], "scale": [1, -0.5, 1], "rotation": {"quaternion": [0, 0, 0, 1]}})"}),
      "t.json:2:52: keyframes[0].scale[1]: must be greater than 0 (got -0.5)");
}

TEST(KeyframesErrors, AllErrorsAreReported) {
  const auto m = messages(
      doc({key("-1"), key("\"a\""),
           R"({"time": 5, "translation": [0, 0], "scale": 0, "rotation": {"quaternion": [0, 0, 0, 0]}})"}));
  EXPECT_EQ(m, (std::vector<std::string>{
                   "t.json:2:10: keyframes[0].time: must not be negative (got -1)",
                   "t.json:3:10: keyframes[1].time: must be a number, got a string",
                   "t.json:4:28: keyframes[2].translation: must have 3 numbers [x, y, z], got 2",
                   "t.json:4:45: keyframes[2].scale: must be greater than 0 (got 0)",
                   "t.json:4:75: keyframes[2].rotation.quaternion: must not be zero (a rotation quaternion "
                   "has length 1)",
               }));
}

TEST(KeyframesErrors, ErrorCap) {
  std::vector<std::string> keys;
  for (int i = 0; i < 80; ++i) keys.push_back(key("-1"));
  const auto r = parse_keyframes(doc(keys), "t.json");
  ASSERT_EQ(r.diagnostics.size(), qs::io::kMaxErrors + 1);
  EXPECT_EQ(r.diagnostics[49].to_string(), "t.json:51:10: keyframes[49].time: must not be negative (got -1)");
  EXPECT_EQ(r.diagnostics[50].to_string(), "t.json:52:10: too many errors; stopping after 50");
}

TEST(KeyframesErrors, DiagnosticFormat) {
  qs::io::Diagnostic d{"a.json", 3, 4, "keyframes[0]", "bad", false};
  EXPECT_EQ(d.to_string(), "a.json:3:4: keyframes[0]: bad");
  d.warning = true;
  EXPECT_EQ(d.to_string(), "a.json:3:4: warning: keyframes[0]: bad");
  EXPECT_EQ((qs::io::Diagnostic{"a.json", 0, 0, "", "cannot open", false}.to_string()),
            "a.json: cannot open");
}

}  // namespace
