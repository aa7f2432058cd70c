// glTF animation import: axes, selection by name and index, the node's own values for paths without a
// channel, normalized integer rotations, CUBICSPLINE's layout, and a corpus of bad files (each written
// here) that must be refused with the file, animation, channel and what was expected.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>

#include "assets/gltf_animation.h"
#include "assets/gltf_loader.h"
#include "gltf_anim_builder.h"
#include "support/errors.h"
#include "support/files.h"
#include "support/mesh_shapes.h"

namespace qs::assets {
namespace {

namespace fs = std::filesystem;
using test::Animation;
using test::Channel;
using test::GltfBuilder;

const float kNaN = std::numeric_limits<float>::quiet_NaN();
const float kInf = std::numeric_limits<float>::infinity();

constexpr auto error_of = &test::error_of<LoadError>;

ImportedAnimation import(const std::vector<Animation>& anims, const AnimationSelection& sel = {},
                         const std::string& nodes = "[{\"name\":\"skull\"}]") {
  GltfBuilder g;
  const std::string rest = test::animation_rest(g, anims, nodes);
  return parse_gltf_animation(g.json(rest), "mem.gltf", ".", sel);
}

TEST(GltfAnimation, ConvertsToTheBooksAxes) {
  // glTF: moves from the origin toward the viewer (+Z) while turning −90° about +Y.
  const float s = std::sqrt(0.5f);
  const ImportedAnimation a = import({{"move",
                                       {{"translation", "LINEAR", {0, 2}, {0, 0, 0, 0, 0, 5}},
                                        {"rotation", "LINEAR", {0, 2}, {0, 0, 0, 1, 0, -s, 0, s}}}}});
  EXPECT_EQ(a.channels, 2u);
  EXPECT_EQ(a.animation_name, "move");
  EXPECT_EQ(a.node_name, "skull");
  const anim::Pose p = a.clip.sample(2.0f);
  EXPECT_EQ(p.translation, glm::vec3(0, 0, -5));  // toward the book's camera, which looks along +Z
  const glm::vec3 x = math::rotate(p.rotation, {1, 0, 0});
  EXPECT_NEAR(x.z, -1.0f, 1e-6f);  // glTF's +X turned toward the viewer (+Z) is −Z here
  EXPECT_EQ(a.clip.sample(1.0f).translation, glm::vec3(0, 0, -2.5f));
  EXPECT_TRUE(a.clip.loop());
  EXPECT_FALSE(a.from_extras);
}

TEST(GltfAnimation, SelectsAnimationAndNodeByNameOrIndex) {
  const std::string nodes = "[{\"name\":\"left\"},{\"name\":\"right\"}]";
  const std::vector<Animation> anims = {{"a", {{"translation", "LINEAR", {0, 1}, {1, 0, 0, 2, 0, 0}, 0}}},
                                        {"b",
                                         {{"translation", "LINEAR", {0, 1}, {3, 0, 0, 4, 0, 0}, 1},
                                          {"scale", "STEP", {0, 1}, {5, 5, 5, 6, 6, 6}, 0}}}};
  EXPECT_EQ(import(anims, {}, nodes).clip.sample(0).translation.x, 1.0f);
  EXPECT_EQ(import(anims, {"b", ""}, nodes).clip.sample(0).translation.x, 3.0f);  // first node it animates
  EXPECT_EQ(import(anims, {"1", "right"}, nodes).node_index, 1u);
  const ImportedAnimation left = import(anims, {"b", "0"}, nodes);
  EXPECT_EQ(left.node_name, "left");
  EXPECT_EQ(left.clip.sample(0.5f).scale, glm::vec3(5));
  EXPECT_EQ(error_of([&] {
              import(anims, {"c", ""}, nodes);
            }),
            "mem.gltf: has no animation named 'c' (animations: 0 'a', 1 'b')");
  EXPECT_EQ(error_of([&] {
              import(anims, {"7", ""}, nodes);
            }),
            "mem.gltf: animation index 7 does not exist (animations: 0 'a', 1 'b')");
  EXPECT_EQ(error_of([&] {
              import(anims, {"a", "right"}, nodes);
            }),
            "mem.gltf: animation 0 'a' does not animate node 1 'right' (it animates node 0 'left')");
  EXPECT_EQ(error_of([&] {
              import(anims, {"", "middle"}, nodes);
            }),
            "mem.gltf: has no node named 'middle' (nodes: 0 'left', 1 'right')");
}

TEST(GltfAnimation, PathsWithoutAChannelKeepTheNodesOwnValues) {
  const std::string nodes = "[{\"name\":\"n\",\"translation\":[1,2,3],\"scale\":[2,2,2]}]";
  const ImportedAnimation a =
      import({{"spin", {{"rotation", "LINEAR", {1, 3}, {0, 0, 0, 1, 0, 1, 0, 0}}}}}, {}, nodes);
  EXPECT_EQ(a.clip.sample(2).translation, glm::vec3(1, 2, -3));
  EXPECT_EQ(a.clip.sample(2).scale, glm::vec3(2));
  // The constant tracks share the rotation's times: the clip stays a keyframe list.
  ASSERT_EQ(a.clip.keys().size(), 2u);
  EXPECT_EQ(a.clip.keys()[1].time, 3.0f);
  EXPECT_EQ(a.clip.start_time(), 1.0f);
}

// glTF 2.0 §3.11: signed c/127 (or /32767) clamped at −1, unsigned c/255 (or /65535).
TEST(GltfAnimation, NormalizedIntegerRotations) {
  struct Case {
    int component;
    std::string bytes;  // two keys of 4 components
    math::Quat second;  // expected second key in glTF axes
  };
  auto pack = [](auto... v) {
    std::string s;
    for (auto x : {v...}) s.append(reinterpret_cast<const char*>(&x), sizeof x);
    return s;
  };
  const std::vector<Case> cases = {
      {5120,
       pack(std::int8_t(0), std::int8_t(0), std::int8_t(0), std::int8_t(127), std::int8_t(-128),
            std::int8_t(0), std::int8_t(0), std::int8_t(0)),
       {-1, 0, 0, 0}},
      {5121,
       pack(std::uint8_t(0), std::uint8_t(0), std::uint8_t(0), std::uint8_t(255), std::uint8_t(0),
            std::uint8_t(255), std::uint8_t(0), std::uint8_t(0)),
       {0, 1, 0, 0}},
      {5122,
       pack(std::int16_t(0), std::int16_t(0), std::int16_t(0), std::int16_t(32767), std::int16_t(0),
            std::int16_t(0), std::int16_t(-32768), std::int16_t(0)),
       {0, 0, -1, 0}},
      {5123,
       pack(std::uint16_t(0), std::uint16_t(0), std::uint16_t(0), std::uint16_t(65535), std::uint16_t(0),
            std::uint16_t(0), std::uint16_t(0), std::uint16_t(65535)),
       {0, 0, 0, 1}},
  };
  for (const Case& c : cases) {
    GltfBuilder g;
    const int in = g.accessor(g.view(std::vector<float>{0, 1}), 5126, 2, "SCALAR");
    const int out = g.accessor(g.view(std::vector<char>(c.bytes.begin(), c.bytes.end())), c.component, 2,
                               "VEC4", ",\"normalized\":true");
    const std::string rest =
        "\"nodes\":[{}],\"scenes\":[{\"nodes\":[0]}],\"animations\":[{\"channels\":[{\"sampler\":0,"
        "\"target\":{\"node\":0,\"path\":\"rotation\"}}],\"samplers\":[{\"input\":" +
        std::to_string(in) + ",\"output\":" + std::to_string(out) + ",\"interpolation\":\"STEP\"}]}]";
    const ImportedAnimation a = parse_gltf_animation(g.json(rest), "int.gltf", ".");
    const math::Quat q = a.clip.sample(1).rotation;
    const math::Quat book{-c.second.x, -c.second.y, c.second.z, c.second.w};
    EXPECT_TRUE(math::equal(q, book)) << c.component << ": " << q.x << " " << q.y << " " << q.z << " " << q.w;
    EXPECT_TRUE(math::equal(a.clip.sample(0).rotation, math::identity())) << c.component;
  }
}

TEST(GltfAnimation, CubicSplineReadsInTangentValueOutTangent) {
  // Key values 0 and 4 at t = 1 and 3 with slope-2 tangents: the Hermite is the line 2(t − 1) in x;
  // in-tangents are nonsense on purpose where they are unused (first key) to show which is which.
  const ImportedAnimation a = import({{"c",
                                       {{"translation",
                                         "CUBICSPLINE",
                                         {1, 3},
                                         {99, 99, 99, 0, 0, 0, 2, 0, 0, 2, 0, 0, 4, 0, 0, -99, -99, -99}}}}});
  const anim::Vec3Track& t = a.clip.tracks().translation;
  ASSERT_EQ(t.in_tangents.size(), 2u);
  EXPECT_EQ(t.in_tangents[0], glm::vec3(99, 99, -99));  // z mirrored
  EXPECT_EQ(t.out_tangents[1], glm::vec3(-99, -99, 99));
  for (float x = 1; x <= 3; x += 0.125f) EXPECT_NEAR(a.clip.sample(x).translation.x, 2 * (x - 1), 1e-5f) << x;
  EXPECT_TRUE(a.clip.keys().empty());  // cubic: no keyframe view
}

TEST(GltfAnimation, ChannelsWithoutANodeAreIgnoredWithAWarning) {
  Animation an{"m", {{"translation", "LINEAR", {0, 1}, {0, 0, 0, 1, 0, 0}}}};
  an.channels.push_back({"scale", "LINEAR", {0, 1}, {1, 1, 1, 2, 2, 2}});
  an.channels[1].target_json = "{\"path\":\"scale\"}";
  const ImportedAnimation a = import({an});
  ASSERT_EQ(a.warnings.size(), 1u);
  EXPECT_EQ(a.warnings[0], "mem.gltf: animation 0 'm': channel 1: targets no node; ignored");
  EXPECT_EQ(a.clip.sample(1).scale, glm::vec3(1));
}

struct BadFile {
  std::string file, bytes, expected;  // expected: the message after "PATH: "
};

// The bad-file corpus: written to a folder, each loaded through load_gltf_animation.
std::vector<BadFile> bad_files() {
  std::vector<BadFile> out;
  const auto add = [&](const std::string& file, std::vector<Animation> anims, const std::string& expected,
                       const std::function<void(GltfBuilder&)>& patch = {},
                       const std::string& nodes = "[{\"name\":\"skull\"}]") {
    GltfBuilder g;
    const std::string rest = test::animation_rest(g, anims, nodes);
    if (patch) patch(g);
    out.push_back({file, file.ends_with(".glb") ? g.glb(rest) : g.json(rest), expected});
  };
  const std::vector<float> t2 = {0, 1}, v2 = {0, 0, 0, 1, 0, 0}, q2 = {0, 0, 0, 1, 0, 0, 0, 1};
  const std::string ch0 = "animation 0 'move': channel 0 (";
  add("weights.gltf", {{"move", {{"weights", "LINEAR", t2, {0, 1}, 0, "SCALAR"}}}},
      "animation 0 'move': animates no node's translation, rotation or scale (it has morph target weights "
      "channels, "
      "which are not supported)");
  add("weights_node.gltf",
      {{"move", {{"translation", "LINEAR", t2, v2}, {"weights", "LINEAR", t2, {0, 1}, 0, "SCALAR"}}}},
      "animation 0 'move': channel 1 (weights of node 0 'skull'): morph target weights are not supported "
      "(only "
      "translation, rotation and scale)");
  Animation pointer{"move", {{"translation", "LINEAR", t2, v2}}};
  pointer.channels[0].target_json =
      "{\"path\":\"pointer\",\"extensions\":{\"KHR_animation_pointer\":{\"pointer\":\"/nodes/0/"
      "translation\"}}}";
  add("pointer.gltf", {pointer},
      "animation 0 'move': channel 0: KHR_animation_pointer channels are not supported (only a node's "
      "translation, "
      "rotation and scale)");
  add("not_increasing.gltf", {{"move", {{"translation", "LINEAR", {0, 1, 1}, {0, 0, 0, 1, 0, 0, 2, 0, 0}}}}},
      ch0 +
          "translation of node 0 'skull'): sampler 0 input: time 2 (1) is not greater than time 1 (1); key "
          "times "
          "must strictly increase");
  add("nan_time.gltf", {{"move", {{"translation", "LINEAR", {0, kNaN}, v2}}}},
      ch0 + "translation of node 0 'skull'): sampler 0 input: time 1 is not a finite number");
  add("negative_time.gltf", {{"move", {{"scale", "LINEAR", {-1, 1}, {1, 1, 1, 2, 2, 2}}}}},
      ch0 +
          "scale of node 0 'skull'): sampler 0 input: time 0 (-1) is negative; key times start at 0 or "
          "later");
  add("count_linear.gltf", {{"move", {{"translation", "LINEAR", {0, 1, 2}, v2}}}},
      ch0 +
          "translation of node 0 'skull'): sampler 0: output accessor 1 has 2 elements, expected 3 (one per "
          "input "
          "time)");
  add("count_cubic.gltf",
      {{"move", {{"translation", "CUBICSPLINE", {0, 1, 2}, {0, 0, 0, 1, 0, 0, 2, 0, 0}}}}},
      ch0 +
          "translation of node 0 'skull'): sampler 0: output accessor 1 has 3 elements, expected 9 (3 per "
          "input "
          "time for CUBICSPLINE: in-tangent, value, out-tangent)");
  add("rotation_vec3.gltf", {{"move", {{"rotation", "LINEAR", t2, v2, 0, "VEC3"}}}},
      ch0 + "rotation of node 0 'skull'): sampler 0 output: accessor 1 has type VEC3, expected VEC4");
  add("translation_vec4.gltf", {{"move", {{"translation", "LINEAR", t2, q2, 0, "VEC4"}}}},
      ch0 + "translation of node 0 'skull'): sampler 0 output: accessor 1 has type VEC4, expected VEC3");
  add("ushort_translation.gltf", {{"move", {{"translation", "LINEAR", t2, v2}}}},
      ch0 +
          "translation of node 0 'skull'): sampler 0 output: accessor 1 has UNSIGNED_SHORT (5123), expected "
          "FLOAT (5126)",
      [](GltfBuilder& g) {
        g.accessors[1] = "{\"bufferView\":1,\"componentType\":5123,\"count\":2,\"type\":\"VEC3\"}";
      });
  add("int_rotation_not_normalized.gltf", {{"move", {{"rotation", "LINEAR", t2, q2}}}},
      ch0 +
          "rotation of node 0 'skull'): sampler 0 output: accessor 1 has SHORT (5122) without "
          "\"normalized\": true, "
          "expected FLOAT (5126) or normalized BYTE, UNSIGNED_BYTE, SHORT or UNSIGNED_SHORT",
      [](GltfBuilder& g) {
        g.accessors[1] = "{\"bufferView\":1,\"componentType\":5122,\"count\":2,\"type\":\"VEC4\"}";
      });
  add("byte_times.gltf", {{"move", {{"translation", "LINEAR", t2, v2}}}},
      ch0 +
          "translation of node 0 'skull'): sampler 0 input: accessor 0 has UNSIGNED_BYTE (5121), expected "
          "FLOAT "
          "(5126) key times",
      [](GltfBuilder& g) {
        g.accessors[0] = "{\"bufferView\":0,\"componentType\":5121,\"count\":2,\"type\":\"SCALAR\"}";
      });
  add("missing_node.gltf", {{"move", {{"translation", "LINEAR", t2, v2, 7}}}},
      "animation 0 'move': channel 0: node 7 does not exist (the file has 1 nodes)");
  add("sparse.gltf", {{"move", {{"translation", "LINEAR", t2, v2}}}},
      ch0 +
          "translation of node 0 'skull'): sampler 0 output: accessor 1 is sparse; sparse accessors are not "
          "supported (write the data out in full)",
      [](GltfBuilder& g) {
        g.accessors[1].insert(
            g.accessors[1].size() - 1,
            ",\"sparse\":{\"count\":1,\"indices\":{\"bufferView\":0,\"componentType\":5125},"
            "\"values\":{\"bufferView\":1}}");
      });
  add("huge_count.gltf", {{"move", {{"translation", "LINEAR", t2, v2}}}},
      ch0 +
          "translation of node 0 'skull'): sampler 0 input: accessor 0 (4000000000000 elements) reaches past "
          "the end "
          "of its bufferView",
      [](GltfBuilder& g) {
        g.accessors[0] =
            "{\"bufferView\":0,\"componentType\":5126,\"count\":4000000000000,\"type\":\"SCALAR\"}";
      });
  add("bad_accessor.gltf", {{"move", {{"translation", "LINEAR", t2, v2}}}},
      ch0 + "translation of node 0 'skull'): sampler 0 output: accessor 1 does not exist (the file has 1)",
      [](GltfBuilder& g) { g.accessors.resize(1); });
  add("bad_interpolation.gltf", {{"move", {{"translation", "SMOOTH", t2, v2}}}},
      ch0 +
          "translation of node 0 'skull'): sampler 0: unknown interpolation 'SMOOTH' (expected LINEAR, STEP "
          "or "
          "CUBICSPLINE)");
  add("bad_path.gltf", {{"move", {{"translation", "LINEAR", t2, v2}, {"color", "LINEAR", t2, v2}}}},
      "animation 0 'move': channel 1 (color of node 0 'skull'): unknown target path 'color' (expected "
      "translation, "
      "rotation or scale)");
  add("duplicate_path.gltf", {{"move", {{"rotation", "LINEAR", t2, q2}, {"rotation", "STEP", t2, q2}}}},
      "animation 0 'move': channel 1 (rotation of node 0 'skull'): channel 0 already animates the rotation "
      "of this "
      "node; a node takes one channel per path");
  add("zero_quaternion.gltf", {{"move", {{"rotation", "LINEAR", t2, {0, 0, 0, 1, 0, 0, 0, 0}}}}},
      ch0 + "rotation of node 0 'skull'): sampler 0: output 1 is the zero quaternion (expected a rotation)");
  add("zero_scale.gltf", {{"move", {{"scale", "LINEAR", t2, {1, 1, 1, 0, 1, 1}}}}},
      ch0 +
          "scale of node 0 'skull'): sampler 0: output 1 has a component <= 0 (zero and negative scales are "
          "not "
          "supported)");
  add("inf_translation.gltf", {{"move", {{"translation", "STEP", t2, {0, 0, 0, kInf, 0, 0}}}}},
      ch0 + "translation of node 0 'skull'): sampler 0: output 1 is not finite");
  add("huge_translation.gltf", {{"move", {{"translation", "STEP", t2, {0, 0, 0, 3e38f, 0, 0}}}}},
      ch0 + "translation of node 0 'skull'): sampler 0: output 1 has a component beyond ±8.5070587e+37");
  add("nan_tangent.gltf", {{"move", {{"translation", "CUBICSPLINE", {0}, {kNaN, 0, 0, 1, 1, 1, 0, 0, 0}}}}},
      ch0 + "translation of node 0 'skull'): sampler 0: output 0 (a tangent) is not finite");
  add("matrix_node.gltf", {{"move", {{"translation", "LINEAR", t2, v2}}}},
      "node 0 'skull' has a matrix; an animated node must give translation, rotation and scale instead (glTF "
      "2.0: a "
      "node targeted by an animation has no matrix)",
      {}, "[{\"name\":\"skull\",\"matrix\":[1,0,0,0,0,1,0,0,0,0,1,0,0,0,0,1]}]");
  add("missing_sampler.gltf", {{"move", {{"translation", "LINEAR", t2, v2}}}},
      "animation 0 'move': channel 0 (translation of node 0 'skull'): sampler 0 does not exist (the "
      "animation has 0)",
      {}, "[{\"name\":\"skull\"}]");
  out.back().bytes.replace(out.back().bytes.find("\"samplers\":[{"), std::string("\"samplers\":[{").size(),
                           "\"samplers\":[],\"x\":[{");
  add("no_animations.gltf", {},
      "has no animations (expected at least one, with translation, rotation or scale channels)",
      [](GltfBuilder& g) { g.view(std::vector<float>{0}); });
  add("count_cubic.glb", {{"move", {{"rotation", "CUBICSPLINE", t2, q2}}}},
      ch0 +
          "rotation of node 0 'skull'): sampler 0: output accessor 1 has 2 elements, expected 6 (3 per input "
          "time for "
          "CUBICSPLINE: in-tangent, value, out-tangent)");
  return out;
}

TEST(GltfAnimation, BadFileCorpusIsRefusedInWords) {
  test::ScratchDir dir("gltf_anim_bad");
  for (const BadFile& b : bad_files()) {
    const fs::path p = dir.write(b.file, b.bytes);
    EXPECT_EQ(error_of([&] { load_gltf_animation(p); }), p.string() + ": " + b.expected) << b.file;
  }
}

// The same hardened entry as meshes: size, depth and version checks come first.
TEST(GltfAnimation, GoesThroughTheHardenedLoader) {
  test::ScratchDir dir("gltf_anim_hard");
  const fs::path v1 = dir.write("v1.gltf", "{\"asset\":{\"version\":\"1.0\"},\"animations\":[]}");
  EXPECT_EQ(error_of([&] { load_gltf_animation(v1); }),
            v1.string() +
                ": glTF version 1.0 is not supported; only glTF 2.0 is (convert 1.0 files, e.g. with "
                "gltf-pipeline)");
  const fs::path deep =
      dir.write("deep.gltf", "{\"asset\":{\"version\":\"2.0\"},\"extras\":" + std::string(100, '[') +
                                 std::string(100, ']') + "}");
  EXPECT_NE(error_of([&] { load_gltf_animation(deep); }).find("JSON nested deeper than 64 levels"),
            std::string::npos);
  const fs::path glb = dir.write("fake.glb", "not a glb");
  EXPECT_EQ(error_of([&] { load_gltf_animation(glb); }),
            glb.string() + ": not a GLB file (wrong magic, expected 'glTF')");
  EXPECT_EQ(error_of([&] { load_gltf_animation(dir.path()); }), dir.path().string() + ": cannot open file");
}

// Found by gltf_animation_mutation_test: tinygltf 2.7 throws std::out_of_range for a GLB whose buffer 0
// has "byteLength": 0; the animation and the mesh loader both refuse it as bad input naming the file.
TEST(GltfAnimation, GlbBufferOfZeroBytesIsRefusedInWords) {
  test::ScratchDir dir("gltf_anim_zero_buffer");
  GltfBuilder g;
  const std::string rest =
      test::animation_rest(g, {{"move", {{"translation", "LINEAR", {0, 1}, {0, 0, 0, 1, 0, 0}}}}});
  std::string glb = g.glb(rest);
  const std::string key = "\"buffers\":[{\"byteLength\":", length = std::to_string(g.bin.size());
  const std::size_t at = glb.find(key + length);
  ASSERT_NE(at, std::string::npos);
  glb.replace(at + key.size(), length.size(), "0" + std::string(length.size() - 1, ' '));  // same size
  const fs::path p = dir.write("zero.glb", glb);
  const std::string expected = p.string() + ": not a readable glTF file (tinygltf: ";
  EXPECT_EQ(error_of([&] { load_gltf_animation(p); }).rfind(expected, 0), 0u)
      << error_of([&] { load_gltf_animation(p); });
  EXPECT_EQ(error_of([&] { load_gltf(p); }).rfind(expected, 0), 0u) << error_of([&] { load_gltf(p); });
}

TEST(GltfAnimation, SummaryListsAnimationsNodesAndChannels) {
  test::ScratchDir dir("gltf_anim_summary");
  GltfBuilder g;
  const std::string rest =
      test::animation_rest(g,
                           {{"walk",
                             {{"translation", "LINEAR", {0, 1, 2}, {0, 0, 0, 1, 0, 0, 2, 0, 0}},
                              {"rotation", "STEP", {0}, {0, 0, 0, 1}}}},
                            {"", {{"scale", "CUBICSPLINE", {0}, {0, 0, 0, 1, 1, 1, 0, 0, 0}, 1}}}},
                           "[{\"name\":\"skull\"},{\"name\":\"jaw\"}]");
  const fs::path p = dir.write("s.gltf", g.json(rest));
  const GltfAnimationSummary s = summarize_gltf_animations(p);
  EXPECT_EQ(s.nodes, (std::vector<std::string>{"skull", "jaw"}));
  ASSERT_EQ(s.animations.size(), 2u);
  EXPECT_EQ(s.animations[0].name, "walk");
  ASSERT_EQ(s.animations[0].channels.size(), 2u);
  EXPECT_EQ(s.animations[0].channels[0].keys, 3u);
  EXPECT_EQ(s.animations[0].channels[1].interpolation, "STEP");
  EXPECT_EQ(s.animations[1].channels[0].node, 1);
  EXPECT_EQ(s.animations[1].channels[0].path, "scale");
}

}  // namespace
}  // namespace qs::assets
