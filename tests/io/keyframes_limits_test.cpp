// Hostile and large inputs: each gives a clear error or a success, never a crash. How long they take is
// bench/io_bench.cpp's job (a wall-clock bound here would pass or fail with the machine's load); the
// over-size file's "refused before it is read" is an address-space bound in keyframes_memory_test.cpp.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "io/keyframes_json.h"
#include "support/files.h"

namespace {

namespace fs = std::filesystem;

std::string only_message(const qs::io::LoadResult& r) {
  return r.diagnostics.size() == 1 ? r.diagnostics[0].to_string()
                                   : "(" + std::to_string(r.diagnostics.size()) + " diagnostics)";
}

// The reader stops at its depth limit: column 69 is the bracket that opens the 65th level, where it
// refuses instead of descending through all 100000 (which would overflow the stack and crash the test).
TEST(KeyframesLimits, HundredThousandOpenBrackets) {
  const auto r = qs::io::parse_keyframes("{\"a\":" + std::string(100000, '['), "deep.json");
  EXPECT_FALSE(r.clip);
  EXPECT_EQ(only_message(r), "deep.json:1:69: nesting deeper than 64 levels");
}

// Issue 11: a top level that is not an object is refused before any of it is parsed (a 64 MiB
// `[0,0,...]` used to build a 3.77 GB tree first).
TEST(KeyframesLimits, TopLevelThatIsNotAnObjectIsRefusedAtOnce) {
  EXPECT_EQ(only_message(qs::io::parse_keyframes(std::string(100000, '['), "deep.json")),
            "deep.json:1:1: must be an object, got an array");
  EXPECT_EQ(only_message(qs::io::parse_keyframes("\xEF\xBB\xBF \r\n\t 12 junk", "n.json")),
            "n.json:2:3: must be an object, got a number");
  EXPECT_EQ(only_message(qs::io::parse_keyframes("  \"s", "s.json")),
            "s.json:1:3: must be an object, got a string");
  EXPECT_EQ(only_message(qs::io::parse_keyframes("nul", "z.json")),
            "z.json:1:1: must be an object, got null");
  // Not a value at all: the parser's own message.
  EXPECT_EQ(only_message(qs::io::parse_keyframes("  }", "c.json")),
            "c.json:1:3: expected a value, got character '}'");
}

TEST(KeyframesLimits, DeepObjectsInsideAKey) {
  std::string deep;
  for (int i = 0; i < 100; ++i) deep += "{\"a\":";
  const auto r = qs::io::parse_keyframes("{\"version\": 1, \"keyframes\": [" + deep, "deep.json");
  EXPECT_FALSE(r.clip);
  // Two levels are used by the document and the list; the 63rd {"a": is the 65th level.
  EXPECT_EQ(only_message(r),
            "deep.json:1:" + std::to_string(30 + 62 * 5) + ": nesting deeper than 64 levels");
}

TEST(KeyframesLimits, TenMegabytesOfSpaces) {
  const auto r = qs::io::parse_keyframes(std::string(10u << 20, ' '), "spaces.json");
  EXPECT_EQ(only_message(r),
            "spaces.json:1:" + std::to_string((10u << 20) + 1) + ": expected a value, got end of input");
}

TEST(KeyframesLimits, ThreeThousandKeysLoad) {
  std::string text = "{\"version\": 1, \"loop\": false, \"keyframes\": [\n";
  for (int i = 0; i < 3000; ++i) {
    text += (i ? ",\n" : "") + std::string("{\"time\": ") + std::to_string(i) +
            ", \"translation\": [1, 2, 3], \"scale\": [1, 2, 3], \"rotation\": {\"axis\": [1, 1, 0], "
            "\"degrees\": " +
            std::to_string(i % 360) + "}}";
  }
  text += "\n]}\n";
  const qs::test::ScratchDir dir("io_many");
  const fs::path p = dir.path() / "many.json";
  std::ofstream(p) << text;
  const auto r = qs::io::load_keyframes(p);
  ASSERT_TRUE(r.clip) << only_message(r);
  EXPECT_EQ(r.clip->size(), 3000u);
  EXPECT_EQ(r.clip->end_time(), 2999.0f);
  EXPECT_FALSE(r.clip->loop());
}

TEST(KeyframesLimits, FileOverTheSizeLimit) {
  const qs::test::ScratchDir dir("io_huge");
  const fs::path p = dir.path() / "huge.json";
  { std::ofstream(p) << " "; }
  fs::resize_file(p, qs::io::kMaxKeyframesFileBytes + 1);  // sparse: costs no disk
  const auto r = qs::io::load_keyframes(p);
  EXPECT_EQ(only_message(r), p.string() + ": file is too large (the limit is 64 MiB)");
}

TEST(KeyframesLimits, MissingFileAndDirectory) {
  EXPECT_EQ(only_message(qs::io::load_keyframes("/nonexistent/x.json")),
            "/nonexistent/x.json: cannot open: No such file or directory");
  EXPECT_EQ(only_message(qs::io::load_keyframes("/tmp")), "/tmp: is a directory, not a keyframes file");
}

TEST(KeyframesLimits, WarningsAfterTheFiftiethAreOnlyCounted) {
  std::string text = "{\"version\": 1, \"keyframes\": [\n";
  for (int i = 0; i < 60; ++i)
    text += (i ? ",\n" : "") + std::string("{\"time\": ") + std::to_string(i) +
            ", \"translation\": [0, 0, 0], \"scale\": 1, \"rotation\": {\"quaternion\": [0, 0, 0, 1.0005]}}";
  text += "\n]}\n";
  const auto r = qs::io::parse_keyframes(text, "w.json");
  ASSERT_TRUE(r.clip);
  EXPECT_EQ(r.clip->size(), 60u);
  ASSERT_EQ(r.diagnostics.size(), qs::io::kMaxWarnings + 1);
  EXPECT_EQ(r.diagnostics[49].to_string(),
            "w.json:51:79: warning: keyframes[49].rotation.quaternion: has length 1.0005, not 1; normalized");
  EXPECT_EQ(r.diagnostics[50].to_string(), "w.json: warning: 10 more warnings not shown");
}

TEST(KeyframesLimits, BinaryGarbage) {
  std::string junk;
  for (int i = 0; i < 4096; ++i) junk += static_cast<char>((i * 7919) & 0xFF);
  const auto r = qs::io::parse_keyframes(junk, "junk.json");
  EXPECT_FALSE(r.clip);
  EXPECT_EQ(r.diagnostics.size(), 1u);
}

}  // namespace
