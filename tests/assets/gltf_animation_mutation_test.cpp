// The glTF animation importer on broken variants of good files (issue 12: never crash, hang or allocate
// from an unchecked count): every number in an exported file's JSON replaced in turn by hostile values
// (counts, offsets, indices, times), and seeded random byte changes in its JSON and BIN chunks. Each
// variant must be refused with a LoadError or give a clip that samples finite poses; anything else
// (another exception, a crash, an ASan report in the asan preset) fails. The tracks clip covers
// CUBICSPLINE and STEP samplers, the skull clip the extras.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>
#include <regex>
#include <string>
#include <typeinfo>
#include <vector>

#include "anim/clip.h"
#include "assets/gltf_animation.h"
#include "assets/gltf_export.h"
#include "assets/gltf_model.h"
#include "assets/shapes.h"

#include "support/cubic_tracks.h"

namespace qs::assets {
namespace {

anim::Clip tracks_clip() {
  return anim::Clip::from_tracks(test::cubic_tracks());
}

std::string exported(const anim::Clip& c) {
  return export_glb_bytes(make_sphere(1.0f, 6, 3), {}, c);
}

struct Glb {
  std::string json, bin;
};

Glb split(const std::string& glb) {
  std::uint32_t len;
  std::memcpy(&len, glb.data() + 12, 4);
  return {glb.substr(20, len), glb.substr(20 + len + 8)};
}

// A GLB from (possibly changed) chunks, with consistent chunk and total lengths so that the variant gets
// past the container checks to the animation data.
std::string join(std::string json, const std::string& bin) {
  while (json.size() % 4) json += ' ';
  std::string out = "glTF";
  const auto u32 = [&](std::size_t v) {
    const std::uint32_t x = static_cast<std::uint32_t>(v);
    out.append(reinterpret_cast<const char*>(&x), 4);
  };
  u32(2);
  u32(12 + 8 + json.size() + 8 + bin.size());
  u32(json.size());
  out += "JSON" + json;
  u32(bin.size());
  out += std::string("BIN\0", 4) + bin;
  return out;
}

struct Outcome {
  int refused = 0, accepted = 0;
};

// Loads one variant; fails the test for anything but a LoadError or a clip that samples finite.
void load(const std::string& bytes, const std::string& what, Outcome& o) {
  try {
    const ImportedAnimation a = parse_gltf_animation(bytes, "m.glb", "/nonexistent/qs-mutation");
    const float t0 = a.clip.start_time(), t1 = a.clip.end_time();
    for (int i = -2; i <= 66; ++i) {
      const glm::mat4 m = anim::world_matrix(a.clip.sample(t0 + (t1 - t0) * float(i) / 64.0f));
      for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) ASSERT_TRUE(std::isfinite(m[c][r])) << what;
    }
    ++o.accepted;
  } catch (const LoadError&) {
    ++o.refused;
  } catch (const std::exception& e) {
    ADD_FAILURE() << what << ": " << typeid(e).name() << ": " << e.what();
  }
}

// Every number in the JSON chunk, replaced in turn by each hostile value.
Outcome mutate_numbers(const std::string& glb) {
  const Glb g = split(glb);
  const std::regex number(R"(-?\d+(\.\d+)?([eE][-+]?\d+)?)");
  const char* const hostile[] = {
      "0",     "-1",     "1",   "3",     "2147483647",       "4294967295",          "4294967296",
      "1e300", "-1e300", "0.5", "1e-45", "9007199254740993", "18446744073709551615"};
  Outcome o;
  for (auto it = std::sregex_iterator(g.json.begin(), g.json.end(), number); it != std::sregex_iterator();
       ++it) {
    const std::size_t at = std::size_t(it->position()), len = std::size_t(it->length());
    for (const char* h : hostile) {
      const std::string json = g.json.substr(0, at) + h + g.json.substr(at + len);
      const std::size_t from = at < 48 ? 0 : at - 48;
      load(join(json, g.bin), "'" + g.json.substr(from, at + len - from) + "' -> " + h, o);
      if (::testing::Test::HasFailure()) return o;
    }
  }
  return o;
}

// Seeded random changes: 1 to 4 bytes of the JSON or BIN chunk set to random values.
Outcome mutate_bytes(const std::string& glb, unsigned seed, int variants) {
  const Glb g = split(glb);
  std::mt19937 gen(seed);
  Outcome o;
  for (int v = 0; v < variants; ++v) {
    std::string json = g.json, bin = g.bin;
    const int changes = 1 + int(gen() % 4);
    for (int c = 0; c < changes; ++c) {
      std::string& s = gen() % 2 ? json : bin;
      s[gen() % s.size()] = char(gen() & 0xFF);
    }
    load(join(json, bin), "random variant " + std::to_string(v) + " (seed " + std::to_string(seed) + ")", o);
    if (::testing::Test::HasFailure()) return o;
  }
  return o;
}

TEST(GltfAnimationMutation, EveryNumberReplacedByHostileValues) {
  for (const anim::Clip& c : {anim::default_clip(), tracks_clip()}) {
    const std::string glb = exported(c);
    Outcome itself;
    load(glb, "the file itself", itself);
    EXPECT_EQ(itself.accepted, 1);
    const Outcome o = mutate_numbers(glb);
    // Both outcomes happen: the variants reach the checks and some still play.
    EXPECT_GT(o.refused, 100);
    EXPECT_GT(o.accepted, 100);
  }
}

TEST(GltfAnimationMutation, RandomByteChanges) {
  for (const anim::Clip& c : {anim::default_clip(), tracks_clip()}) {
    const Outcome o = mutate_bytes(exported(c), 12, 2000);
    EXPECT_GT(o.refused, 0);
    EXPECT_GT(o.accepted, 0);
  }
}

}  // namespace
}  // namespace qs::assets
