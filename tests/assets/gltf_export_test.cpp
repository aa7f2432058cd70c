// glTF export: JSON keyframes → GLB → import gives the same poses (1000 times, key times ± 1e-6), with
// and without the file's extras; cubic and differently timed tracks come back bit for bit; the mesh comes
// back through load_gltf unchanged; the file's layout read with an independent JSON parser.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <functional>
#include <random>

#include "assets/gltf_animation.h"
#include "assets/gltf_export.h"
#include "assets/gltf_loader.h"
#include "assets/load_mesh.h"
#include "io/keyframes_json.h"
#include "support/cubic_tracks.h"
#include "support/files.h"
#include "support/mesh_shapes.h"

namespace qs::assets {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

anim::Clip json_clip(const std::string& text) {
  io::LoadResult r = io::parse_keyframes(text, "mem.json");
  EXPECT_TRUE(r.ok()) << (r.diagnostics.empty() ? "" : r.diagnostics[0].to_string());
  return std::move(*r.clip);
}

anim::Clip skull_json() {
  io::LoadResult r = io::load_keyframes(fs::path(QS_SOURCE_DIR) / "assets/animations/skull.json");
  EXPECT_TRUE(r.ok());
  return std::move(*r.clip);
}

// 1000 times over the clip and a little outside it, including every key time and key time ± 1e-6.
std::vector<float> probe_times(const anim::Clip& c) {
  std::vector<float> ts;
  for (const float t : c.times()) ts.insert(ts.end(), {t, t - 1e-6f, t + 1e-6f});
  std::mt19937 gen(5);
  std::uniform_real_distribution<float> u(c.start_time() - 0.5f, c.end_time() + 0.5f);
  while (ts.size() < 1000) ts.push_back(u(gen));
  return ts;
}

float pose_distance(const anim::Pose& a, const anim::Pose& b) {
  const float dt = glm::length(a.translation - b.translation), ds = glm::length(a.scale - b.scale);
  // q and −q are one rotation.
  const float dq =
      std::min(math::norm(math::sub(a.rotation, b.rotation)), math::norm(math::add(a.rotation, b.rotation)));
  return std::max({dt, ds, dq});
}

void expect_same_poses(const anim::Clip& a, const anim::Clip& b, float tolerance) {
  for (const float t : probe_times(a))
    ASSERT_LE(pose_distance(a.sample(t), b.sample(t)), tolerance) << "t = " << t;
}

// The GLB's JSON chunk, parsed independently of the exporter.
json glb_json(const std::string& glb) {
  std::uint32_t len;
  std::memcpy(&len, glb.data() + 12, 4);
  return json::parse(glb.substr(20, len));
}

// The GLB with its JSON chunk changed by `edit` (re-padded; the BIN chunk kept as it is).
std::string edited(const std::string& glb, const std::function<void(json&)>& edit) {
  json j = glb_json(glb);
  edit(j);
  std::string text = j.dump();
  while (text.size() % 4) text += ' ';
  std::uint32_t len;
  std::memcpy(&len, glb.data() + 12, 4);
  const std::string bin = glb.substr(20 + len);
  std::string out = glb.substr(0, 12);
  const std::uint32_t total = std::uint32_t(12 + 8 + text.size() + bin.size()),
                      jl = std::uint32_t(text.size());
  std::memcpy(out.data() + 8, &total, 4);
  out.append(reinterpret_cast<const char*>(&jl), 4);
  return out + "JSON" + text + bin;
}

std::string without_extras(const std::string& glb) {
  return edited(glb, [](json& j) { j["animations"][0].erase("extras"); });
}

const Mesh& sphere() {
  static const Mesh m = [] {
    Mesh s = test::icosphere(2, {0, 1, 2});
    s.uvs.assign(s.positions.size(), glm::vec2(0.5f));
    return s;
  }();
  return m;
}

ImportedAnimation reimport(const std::string& glb) {
  return parse_gltf_animation(glb, "out.glb", ".");
}

TEST(GltfExport, SkullJsonRoundTripsExactly) {
  const anim::Clip c = skull_json();
  const std::string glb = export_glb_bytes(sphere(), {}, c);
  const ImportedAnimation back = reimport(glb);
  EXPECT_TRUE(back.from_extras);
  EXPECT_EQ(back.channels, 3u);
  EXPECT_EQ(back.node_name, "skull");
  EXPECT_TRUE(back.warnings.empty());
  EXPECT_EQ(back.clip.loop(), c.loop());
  ASSERT_EQ(back.clip.keys().size(), c.keys().size());
  expect_same_poses(c, back.clip, 1e-6f);
  EXPECT_EQ(io::to_json(back.clip), io::to_json(c));  // the same keyframes file, byte for byte
  EXPECT_EQ(back.keyframes_json, "");                 // none was given
  // The channels alone (a viewer's view, no extras) give the same poses too.
  const ImportedAnimation plain = reimport(without_extras(glb));
  EXPECT_FALSE(plain.from_extras);
  expect_same_poses(c, plain.clip, 1e-6f);
}

// The keyframes file's own text rides along in the extras and comes back as it was.
TEST(GltfExport, KeyframesTextComesBackAsWritten) {
  const std::string text = read_file(fs::path(QS_SOURCE_DIR) / "assets/animations/skull.json");
  const anim::Clip c = json_clip(text);
  const std::string glb = export_glb_bytes(sphere(), {}, c, {}, text);
  EXPECT_EQ(glb_json(glb)["animations"][0]["extras"]["quatskull"]["keyframes_json"], text);
  const ImportedAnimation back = reimport(glb);
  EXPECT_TRUE(back.from_extras);
  EXPECT_EQ(back.keyframes_json, text);
  EXPECT_TRUE(back.warnings.empty());
  // Not a string: ignored with a warning, the keyframes still come from the extras.
  const ImportedAnimation odd = reimport(edited(
      glb, [](json& j) { j["animations"][0]["extras"]["quatskull"]["keyframes_json"] = json::array(); }));
  EXPECT_TRUE(odd.from_extras);
  EXPECT_EQ(odd.keyframes_json, "");
  ASSERT_EQ(odd.warnings.size(), 1u);
  EXPECT_EQ(odd.warnings[0],
            "out.glb: animation 0 'skull': extras.quatskull.keyframes_json ignored (not a string)");
  // Clips that are not keyframe lists have no keyframes file to keep.
  anim::Tracks t;
  t.translation.times = {0, 1};
  t.translation.values = {{0, 0, 0}, {1, 0, 0}};
  t.translation.interpolation.assign(2, anim::Interpolation::Linear);
  t.scale.times = {0, 2};
  t.scale.values.assign(2, glm::vec3(1));
  t.scale.interpolation.assign(2, anim::Interpolation::Linear);
  const std::string tracks = export_glb_bytes(sphere(), {}, anim::Clip::from_tracks(t), {}, text);
  EXPECT_FALSE(glb_json(tracks)["animations"][0]["extras"]["quatskull"].contains("keyframes_json"));
}

TEST(GltfExport, MixedStepAndLinearWithoutLoopRoundTrips) {
  const anim::Clip c = json_clip(R"({"version": 1, "loop": false, "keyframes": [
    {"time": 0, "interpolation": "step", "translation": [0, 0, 1], "scale": 1, "rotation": {"axis": [0, 1, 0], "degrees": 10}},
    {"time": 1.5, "translation": [2, 0, -3], "scale": [1, 2, 3], "rotation": {"axis": [1, 0, 0], "degrees": 80}},
    {"time": 2, "interpolation": "step", "translation": [4, 1, 0], "scale": 0.5, "rotation": {"axis": [0, 0, 1], "degrees": -60}},
    {"time": 3.25, "translation": [0, 5, 5], "scale": 2, "rotation": {"quaternion": [0, 0, 0, 1]}}]})");
  const std::string glb = export_glb_bytes(sphere(), {}, c);
  const json j = glb_json(glb);
  EXPECT_EQ(j["animations"][0]["samplers"][0]["interpolation"], "LINEAR");
  const ImportedAnimation back = reimport(glb);
  EXPECT_TRUE(back.from_extras);
  EXPECT_FALSE(back.clip.loop());
  EXPECT_EQ(io::to_json(back.clip), io::to_json(c));
  expect_same_poses(c, back.clip, 1e-6f);
  // Without extras: a STEP segment becomes a hold until one float step before the next key.
  const ImportedAnimation plain = reimport(without_extras(glb));
  EXPECT_EQ(plain.clip.sample(1.4f).translation, glm::vec3(0, 0, 1));
  EXPECT_EQ(plain.clip.sample(std::nextafter(1.5f, 0.0f)).translation, glm::vec3(0, 0, 1));
  EXPECT_EQ(plain.clip.sample(1.5f).translation, glm::vec3(2, 0, -3));
}

TEST(GltfExport, AllStepClipIsWrittenAsStep) {
  const anim::Clip c = json_clip(R"({"version": 1, "keyframes": [
    {"time": 0, "interpolation": "step", "translation": [0, 0, 1], "scale": 1, "rotation": {"quaternion": [0, 0, 0, 1]}},
    {"time": 1, "interpolation": "step", "translation": [1, 0, 1], "scale": 2, "rotation": {"quaternion": [0, 1, 0, 0]}}]})");
  const json j = glb_json(export_glb_bytes(sphere(), {}, c));
  for (int p = 0; p < 3; ++p) EXPECT_EQ(j["animations"][0]["samplers"][p]["interpolation"], "STEP");
}

TEST(GltfExport, CubicAndDifferentlyTimedTracksComeBackBitForBit) {
  const anim::Clip c = anim::Clip::from_tracks(test::cubic_tracks(), false);
  const std::string glb = export_glb_bytes(sphere(), {}, c);
  const json j = glb_json(glb);
  EXPECT_EQ(j["animations"][0]["samplers"][0]["interpolation"], "CUBICSPLINE");
  EXPECT_EQ(j["animations"][0]["samplers"][2]["interpolation"], "STEP");
  const ImportedAnimation back = reimport(glb);
  EXPECT_FALSE(back.clip.loop());
  const anim::Tracks &a = c.tracks(), &b = back.clip.tracks();
  EXPECT_EQ(a.translation.times, b.translation.times);
  EXPECT_EQ(a.translation.values, b.translation.values);
  EXPECT_EQ(a.translation.in_tangents, b.translation.in_tangents);
  EXPECT_EQ(a.translation.out_tangents, b.translation.out_tangents);
  EXPECT_EQ(a.scale.times, b.scale.times);
  EXPECT_EQ(a.scale.values, b.scale.values);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_TRUE(math::equal(a.rotation.values[i], b.rotation.values[i]));
    EXPECT_TRUE(math::equal(a.rotation.in_tangents[i], b.rotation.in_tangents[i]));
  }
  expect_same_poses(c, back.clip, 0.0f);
}

TEST(GltfExport, ChannelsAreInGltfAxes) {
  const anim::Clip c = skull_json();
  const std::string glb = export_glb_bytes(sphere(), {}, c);
  const json j = glb_json(glb);
  // Read key 1's translation and rotation out of the BIN chunk by hand.
  std::uint32_t jl;
  std::memcpy(&jl, glb.data() + 12, 4);
  const char* bin = glb.data() + 20 + jl + 8;
  const auto element = [&](int sampler, int key, int comps, float* out) {
    const int acc = j["animations"][0]["samplers"][sampler]["output"];
    const int view = j["accessors"][acc]["bufferView"];
    const std::size_t off = j["bufferViews"][view]["byteOffset"];
    std::memcpy(out, bin + off + std::size_t(key * comps) * 4, std::size_t(comps) * 4);
  };
  float t[3], r[4];
  element(0, 1, 3, t);
  element(1, 1, 4, r);
  const anim::Keyframe& k = c.keys()[1];
  EXPECT_EQ(glm::vec3(t[0], t[1], t[2]), glm::vec3(k.translation.x, k.translation.y, -k.translation.z));
  EXPECT_EQ(r[0], -k.rotation.x);
  EXPECT_EQ(r[1], -k.rotation.y);
  EXPECT_EQ(r[2], k.rotation.z);
  EXPECT_EQ(r[3], k.rotation.w);
  // Layout: node 0 animated, rest scale (1, 1, −1), child node 1 with the mesh under (1, 1, −1).
  EXPECT_EQ(j["nodes"][0]["scale"], json({1.0, 1.0, -1.0}));
  EXPECT_EQ(j["nodes"][0]["children"], json({1}));
  EXPECT_EQ(j["nodes"][1]["mesh"], 0);
  EXPECT_EQ(j["nodes"][1]["scale"], json({1.0, 1.0, -1.0}));
  for (int p = 0; p < 3; ++p) EXPECT_EQ(j["animations"][0]["channels"][p]["target"]["node"], 0);
  EXPECT_EQ(j["animations"][0]["samplers"][0]["input"],
            j["animations"][0]["samplers"][1]["input"]);  // shared times
}

TEST(GltfExport, MeshComesBackThroughTheMeshLoader) {
  test::ScratchDir dir("gltf_export_mesh");
  const fs::path p = dir.path() / "out.glb";
  ExportMaterial m;
  m.base_color = {0.9f, 0.8f, 0.7f, 1.0f};
  m.roughness = 0.2f;
  export_glb(p, sphere(), m, skull_json());
  const Mesh back = load_gltf(p);
  EXPECT_EQ(back.positions, sphere().positions);
  EXPECT_EQ(back.indices, sphere().indices);
  ASSERT_EQ(back.normals.size(), sphere().normals.size());
  for (std::size_t i = 0; i < back.normals.size(); ++i)
    EXPECT_LT(glm::length(back.normals[i] - sphere().normals[i]), 1e-6f);
  EXPECT_EQ(back.uvs, sphere().uvs);
  const json j = glb_json(read_file(p));
  EXPECT_EQ(j["materials"][0]["pbrMetallicRoughness"]["roughnessFactor"], double(0.2f));
  EXPECT_EQ(j["meshes"][0]["primitives"][0]["material"], 0);
}

// The bundled skull as the scene loads it, exported and loaded again: the same vertices bit for bit, normals
// included (the loader normalizes normals, which is not a no-op on every unit float vector), so that
// `--model OUT.glb` renders exactly the picture of the bundled model.
TEST(GltfExport, SkullMeshComesBackBitForBit) {
  test::ScratchDir dir("gltf_export_skull");
  const Mesh skull = load_mesh(fs::path(QS_SOURCE_DIR) / "assets/models/skull.glb");
  const fs::path p = dir.path() / "skull.glb";
  export_glb(p, skull, {}, skull_json());
  const Mesh back = load_mesh(p);
  EXPECT_EQ(back.positions, skull.positions);
  EXPECT_EQ(back.indices, skull.indices);
  EXPECT_EQ(back.uvs, skull.uvs);
  ASSERT_EQ(back.normals.size(), skull.normals.size());
  std::size_t differ = 0;
  for (std::size_t i = 0; i < back.normals.size(); ++i) differ += back.normals[i] != skull.normals[i];
  EXPECT_EQ(differ, 0u) << "of " << skull.normals.size() << " normals";
}

TEST(GltfExport, RefusalsLeaveTheOldFile) {
  test::ScratchDir dir("gltf_export_refuse");
  const fs::path p = dir.write("keep.glb", "old");
  EXPECT_THROW(export_glb(p, sphere(), {}, anim::Clip{}), std::invalid_argument);
  anim::Tracks t = test::cubic_tracks();
  t.translation.interpolation[1] = anim::Interpolation::Linear;
  EXPECT_THROW(export_glb(p, sphere(), {}, anim::Clip::from_tracks(t)), std::invalid_argument);
  EXPECT_THROW(export_glb(p, Mesh{}, {}, skull_json()), std::invalid_argument);
  EXPECT_EQ(read_file(p), "old");
  EXPECT_THROW(export_glb(dir.path(), sphere(), {}, skull_json()), std::runtime_error);  // a folder
}

// The lecture's keys as "cubic" keyframes (plus `last` on key 2, to mix in another interpolation).
anim::Clip cubic_skull(const char* key2 = "cubic") {
  return json_clip(
      std::string(R"({"version": 1, "keyframes": [
    {"time": 0, "interpolation": "cubic", "translation": [-7, 0, 0], "scale": 0.25, "rotation": {"axis": [0, 1, 0], "degrees": 30}},
    {"time": 2, "interpolation": "cubic", "translation": [0, 2, 10], "scale": 0.5, "rotation": {"axis": [1, 1, 2], "degrees": 45}},
    {"time": 4, "interpolation": ")") +
      key2 + R"(", "translation": [7, 0, 0], "scale": 0.25, "rotation": {"axis": [0, 1, 0], "degrees": -30}},
    {"time": 6, "interpolation": "cubic", "translation": [0, 1, -10], "scale": 0.5, "rotation": {"axis": [1, 0, 0], "degrees": 70}},
    {"time": 8, "translation": [-7, 0, 0], "scale": 0.25, "rotation": {"axis": [0, 1, 0], "degrees": 30}}]})");
}

// The angle of the rotation between two unit quaternions.
double rotation_angle(math::Quat p, math::Quat q) {
  if (math::dot(p, q) < 0) q = math::scale(q, -1);
  return 4 * std::asin(std::min(1.0, 0.5 * double(math::norm(math::sub(q, p)))));
}

// Translation and scale as CUBICSPLINE with the Catmull-Rom tangents; the SQUAD rotation as LINEAR
// samples: a viewer (no extras) sees the same translation and scale and a rotation within 5e-4 rad of
// SQUAD's; quatskull (extras) reads the cubic keyframes back exactly.
TEST(GltfExport, CubicKeyframesAsCubicSplineAndSampledSquad) {
  const anim::Clip c = cubic_skull();
  const std::string glb = export_glb_bytes(sphere(), {}, c);
  const json j = glb_json(glb);
  EXPECT_EQ(j["animations"][0]["samplers"][0]["interpolation"], "CUBICSPLINE");
  EXPECT_EQ(j["animations"][0]["samplers"][1]["interpolation"], "LINEAR");
  EXPECT_EQ(j["animations"][0]["samplers"][2]["interpolation"], "CUBICSPLINE");
  const ImportedAnimation plain = reimport(without_extras(glb));
  EXPECT_FALSE(plain.from_extras);
  // The tangents the file holds, back in book axes: key 1's is (p2 − p0)/(t2 − t0) = (14, 0, 0)/4.
  const anim::Vec3Track& tr = plain.clip.tracks().translation;
  EXPECT_EQ(tr.in_tangents[1], glm::vec3(3.5f, 0, 0));
  EXPECT_EQ(tr.out_tangents[1], glm::vec3(3.5f, 0, 0));
  EXPECT_EQ(tr.out_tangents[0], glm::vec3(3.5f, 1, 5));  // one-sided: (p1 − p0)/2
  EXPECT_EQ(tr.in_tangents, c.tracks().translation.in_tangents);
  EXPECT_EQ(plain.clip.tracks().scale.out_tangents, c.tracks().scale.out_tangents);
  // Every rotation key is a key of the sampled channel, with samples between.
  const anim::QuatTrack& ro = plain.clip.tracks().rotation;
  EXPECT_GT(ro.size(), c.size());
  EXPECT_LE(ro.size(), 4 * 256 + 1);
  double worst = 0;
  for (const float t : probe_times(c)) {
    const anim::Pose a = c.sample(t), b = plain.clip.sample(t);
    ASSERT_LE(glm::length(a.translation - b.translation), 1e-5f) << t;
    ASSERT_LE(glm::length(a.scale - b.scale), 1e-6f) << t;
    worst = std::max(worst, rotation_angle(a.rotation, b.rotation));
  }
  std::printf(
      "cubic export: %zu rotation keys for %zu SQUAD keys; worst rotation error without extras %.2g rad\n",
      ro.size(), c.size(), worst);
  EXPECT_LT(worst, 6e-4);
  // quatskull reads the keyframes back from the extras: the same cubic clip.
  const ImportedAnimation back = reimport(glb);
  EXPECT_TRUE(back.from_extras);
  EXPECT_TRUE(back.warnings.empty());
  EXPECT_EQ(io::to_json(back.clip), io::to_json(c));
  expect_same_poses(c, back.clip, 1e-6f);
}

// Keyframes mixing "cubic" and "linear": translation and scale stay one CUBICSPLINE sampler, a linear
// segment with its slope as both tangents (the same straight line).
TEST(GltfExport, CubicMixedWithLinearKeyframes) {
  const anim::Clip c = cubic_skull("linear");
  const std::string glb = export_glb_bytes(sphere(), {}, c);
  EXPECT_EQ(glb_json(glb)["animations"][0]["samplers"][0]["interpolation"], "CUBICSPLINE");
  const ImportedAnimation plain = reimport(without_extras(glb));
  for (float t = 4.0f; t <= 6.0f; t += 0.01f) {
    const glm::vec3 line = glm::vec3(7, 0, 0) + (t - 4.0f) / 2.0f * glm::vec3(-7, 1, -10);
    ASSERT_LE(glm::length(plain.clip.sample(t).translation - line), 1e-5f) << t;
  }
  expect_same_poses(c, reimport(glb).clip, 1e-6f);
}

TEST(GltfExport, CubicMixedWithStepKeyframesIsRefused) {
  try {
    export_glb_bytes(sphere(), {}, cubic_skull("step"));
    FAIL() << "exported";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(),
                 "export: the translation track mixes CUBICSPLINE with other interpolations, which one glTF "
                 "sampler cannot hold (keyframes that mix \"cubic\" and \"step\")");
  }
}

// A half turn in one cubic segment still stays within the piece limit, finite and close.
TEST(GltfExport, SampledSquadOfAHalfTurn) {
  const anim::Clip c = json_clip(R"({"version": 1, "keyframes": [
    {"time": 0, "interpolation": "cubic", "translation": [0, 0, 0], "scale": 1, "rotation": {"axis": [0, 1, 0], "degrees": 0}},
    {"time": 1, "interpolation": "cubic", "translation": [0, 0, 0], "scale": 1, "rotation": {"axis": [0, 1, 0], "degrees": 179}},
    {"time": 1.001, "interpolation": "cubic", "translation": [0, 0, 0], "scale": 1, "rotation": {"axis": [1, 0, 0], "degrees": 90}}]})");
  const ImportedAnimation plain = reimport(without_extras(export_glb_bytes(sphere(), {}, c)));
  EXPECT_LE(plain.clip.tracks().rotation.size(), 2 * 256 + 1);
  double worst = 0;
  for (float t = 0; t <= 1.001f; t += 0.0005f)
    worst = std::max(worst, rotation_angle(c.sample(t).rotation, plain.clip.sample(t).rotation));
  EXPECT_LT(worst, 6e-4);
}

}  // namespace
}  // namespace qs::assets
