// "interpolation": "cubic" in the keyframes format: read, refused where its tangents cannot be
// interpolated (at the key's own line:column), written back by to_json and by the author-form writer.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "io/keyframes_authored.h"
#include "io/keyframes_json.h"

namespace {

using qs::anim::Interpolation;
using qs::io::parse_keyframes;

// Key i on line i + 2; "interpolation" value at column 30 when `mode` is given.
std::string key(const std::string& time, const std::string& x, const std::string& mode) {
  std::string s = R"({"time": )" + time;
  if (!mode.empty()) s += R"(, "interpolation": ")" + mode + "\"";
  return s + R"(, "translation": [)" + x +
         R"(, 0, 0], "scale": 1, "rotation": {"axis": [0, 1, 0], "degrees": 1)" + time + "}}";
}

std::string doc(const std::vector<std::string>& keys) {
  std::string s = "{\"version\": 1, \"keyframes\": [\n";
  for (std::size_t i = 0; i < keys.size(); ++i) s += keys[i] + (i + 1 < keys.size() ? ",\n" : "\n");
  return s + "]}\n";
}

TEST(KeyframesCubic, ReadsCubicKeys) {
  const std::string text =
      doc({key("0", "0", "cubic"), key("1", "1", "cubic"), key("3", "-2", ""), key("4", "0", "step")});
  const auto r = parse_keyframes(text, "t.json");
  ASSERT_TRUE(r.clip.has_value());
  EXPECT_TRUE(r.diagnostics.empty());
  ASSERT_EQ(r.clip->keys().size(), 4u);
  EXPECT_EQ(r.clip->keys()[0].interpolation, Interpolation::Cubic);
  EXPECT_EQ(r.clip->keys()[1].interpolation, Interpolation::Cubic);
  EXPECT_EQ(r.clip->keys()[2].interpolation, Interpolation::Linear);  // no field: as before
  EXPECT_EQ(r.clip->keys()[3].interpolation, Interpolation::Step);
  // Segment 1 (1 s → 3 s) is a Catmull-Rom curve: at its middle (p1 + p2)/2 + d·(m1 − m2)/8 with
  // m1 = (p2 − p0)/3 = −2/3, m2 = (p3 − p1)/3 = −1/3 and d = 2: −1/2 − 1/12.
  EXPECT_NEAR(r.clip->sample(2.0f).translation.x, -0.5f - 1.0f / 12, 1e-6f);
}

TEST(KeyframesCubic, AFileWithoutItReadsAsBefore) {
  const std::string text = doc({key("0", "0", ""), key("2", "4", "")});
  const auto r = parse_keyframes(text, "t.json");
  ASSERT_TRUE(r.clip.has_value());
  EXPECT_EQ(r.clip->sample(1.0f).translation.x, 2.0f);  // linear
  EXPECT_EQ(qs::io::to_json(*r.clip).find("cubic"), std::string::npos);
}

// Keys 1 s apart with values 1.6e38 apart: the cubic's tangent times the segment is beyond ±8.5e37.
// The error points at the key's own "interpolation" (line 2, column 30).
TEST(KeyframesCubic, TangentTooLargeIsReportedAtTheKey) {
  const std::string text = doc({key("0", "-8e37", "cubic"), key("1", "8e37", "cubic"), key("2", "0", "")});
  const auto r = parse_keyframes(text, "t.json");
  EXPECT_FALSE(r.clip.has_value());
  ASSERT_EQ(r.diagnostics.size(), 1u);
  EXPECT_EQ(r.diagnostics[0].to_string(),
            "t.json:2:30: keyframes[0].interpolation: 'cubic': the translation tangent from the neighbouring "
            "keys (change per second) is too large to interpolate: each component times the segment length "
            "(1 s) must be within ±8.5070587e+37");
  // The same keys linear are fine.
  EXPECT_TRUE(
      parse_keyframes(doc({key("0", "-8e37", ""), key("1", "8e37", ""), key("2", "0", "")}), "t.json").ok());
}

TEST(KeyframesCubic, ToJsonWritesCubicAndReadsBackBitIdentical) {
  const auto r = parse_keyframes(doc({key("0", "0.1", "cubic"), key("1.5", "1.7", "cubic"),
                                      key("3", "-2.3", "step"), key("4", "0", "")}),
                                 "t.json");
  ASSERT_TRUE(r.clip.has_value());
  const std::string json = qs::io::to_json(*r.clip);
  EXPECT_NE(json.find("\"interpolation\": \"cubic\""), std::string::npos);
  const auto back = parse_keyframes(json, "back.json");
  ASSERT_TRUE(back.clip.has_value());
  for (std::size_t i = 0; i < 4; ++i)
    EXPECT_EQ(back.clip->keys()[i].interpolation, r.clip->keys()[i].interpolation);
  for (float t = -0.5f; t < 4.5f; t += 0.01f) {
    EXPECT_EQ(back.clip->sample(t).translation, r.clip->sample(t).translation);
    EXPECT_TRUE(qs::math::equal(back.clip->sample(t).rotation, r.clip->sample(t).rotation));
  }
}

// The author-form writer keeps "cubic": unchanged files byte for byte, edited keys keep their field;
// the editor's interpolation choice writes its word ("step", "linear", "cubic") in place.
TEST(KeyframesCubic, AuthoredWriterKeepsCubic) {
  const std::string text = doc({key("0", "0", "cubic"), key("1", "1", "cubic"), key("2", "0", "")});
  const auto f = qs::io::read_authored(text);
  ASSERT_TRUE(f.has_value());
  std::vector<qs::io::KeyFields> keys;
  for (const auto& k : f->keys) keys.push_back(k.fields);
  EXPECT_EQ(keys[0].interpolation, qs::anim::Interpolation::Cubic);
  EXPECT_EQ(keys[2].interpolation, qs::anim::Interpolation::Linear);
  const std::vector<int> origin = {0, 1, 2};
  EXPECT_EQ(qs::io::write_authored(*f, keys, origin, true), text);
  keys[1].translation.x = 2.5f;
  const std::string moved = qs::io::write_authored(*f, keys, origin, true);
  EXPECT_NE(moved.find(R"({"time": 1, "interpolation": "cubic", "translation": [2.5, 0, 0])"),
            std::string::npos)
      << moved;
  keys[1].interpolation = qs::anim::Interpolation::Step;
  const std::string stepped = qs::io::write_authored(*f, keys, origin, true);
  EXPECT_NE(stepped.find(R"({"time": 1, "interpolation": "step", )"), std::string::npos) << stepped;
  const auto again = qs::io::read_authored(stepped);
  ASSERT_TRUE(again.has_value());
  std::vector<qs::io::KeyFields> now;
  for (const auto& k : again->keys) now.push_back(k.fields);
  EXPECT_EQ(now[1].interpolation, qs::anim::Interpolation::Step);
  now[1].interpolation = qs::anim::Interpolation::Linear;
  const std::string unstepped = qs::io::write_authored(*again, now, origin, true);
  EXPECT_NE(unstepped.find(R"({"time": 1, "interpolation": "linear", )"), std::string::npos) << unstepped;
  EXPECT_TRUE(parse_keyframes(unstepped, "t.json").ok());
  // A key without the field (linear by default) made cubic gets it appended.
  now[2].interpolation = qs::anim::Interpolation::Cubic;
  const std::string cubic = qs::io::write_authored(*again, now, origin, true);
  EXPECT_NE(cubic.find(R"("interpolation": "cubic"})"), std::string::npos) << cubic;
  const auto parsed = parse_keyframes(cubic, "t.json");
  ASSERT_TRUE(parsed.ok());
  EXPECT_EQ(parsed.clip->keys()[2].interpolation, qs::anim::Interpolation::Cubic);
}

}  // namespace
