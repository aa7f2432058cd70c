// Writes the GLB files the external checks (validate.mjs, three_sample.mjs) read, and for each the poses
// quatskull samples from it, one JSON line per time like `quatskull pose`: {"time": t, "world": [16]}
// (book axes, column-major). The poses come from importing the written file again, so they are what
// quatskull plays from it. Clips: the shipped skull.json (LINEAR) on the shipped skull.glb, an all-STEP
// and a STEP/LINEAR clip, and CUBICSPLINE tracks of different lengths.
//   gltf_samples OUT_DIR MODEL.glb SKULL.json
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include "assets/gltf_animation.h"
#include "assets/gltf_export.h"
#include "assets/load_mesh.h"
#include "io/keyframes_json.h"

namespace {

namespace fs = std::filesystem;
using namespace qs;

anim::Clip from_json(const std::string& text) {
  io::LoadResult r = io::parse_keyframes(text, "sample.json");
  if (!r.ok()) throw std::runtime_error("sample clip: " + r.diagnostics.at(0).to_string());
  return std::move(*r.clip);
}

anim::Clip cubic_clip() {
  anim::Tracks t;
  for (int i = 0; i < 7; ++i) {  // translation: 7 keys over 0..6 s
    const float x = float(i);
    t.translation.times.push_back(x);
    t.translation.values.push_back({3 * std::sin(x), 0.5f * x, 2 * std::cos(x)});
    t.translation.in_tangents.push_back({3 * std::cos(x), 0.5f, -2 * std::sin(x)});
    t.translation.out_tangents.push_back({2 * std::cos(x), 0.25f, -std::sin(x)});
  }
  t.translation.interpolation.assign(7, anim::Interpolation::CubicSpline);
  for (int i = 0; i < 4; ++i) {  // rotation: 4 keys over 0..5 s, tangents of a spin about (1, 2, 3)
    const float x = 5.0f * float(i) / 3;
    t.rotation.times.push_back(x);
    t.rotation.values.push_back(math::from_axis_angle({1, 2, 3}, 0.9f * x));
    const math::Quat v = math::from_axis_angle({1, 2, 3}, 0.9f * x + 1.5707964f);
    t.rotation.in_tangents.push_back(math::scale(v, 0.45f));
    t.rotation.out_tangents.push_back(math::scale(v, 0.3f));
  }
  t.rotation.interpolation.assign(4, anim::Interpolation::CubicSpline);
  t.scale.times = {0.5f, 3.0f};
  t.scale.values = {glm::vec3(0.25f), glm::vec3(0.5f, 0.3f, 0.4f)};
  t.scale.in_tangents = {glm::vec3(0), glm::vec3(0.1f)};
  t.scale.out_tangents = {glm::vec3(0.2f), glm::vec3(0)};
  t.scale.interpolation.assign(2, anim::Interpolation::CubicSpline);
  return anim::Clip::from_tracks(std::move(t));
}

// Key times, key times ± 1e-6 and random times in [0, end]: at least 600.
std::vector<float> times_for(const anim::Clip& c) {
  std::vector<float> ts;
  for (const float t : c.times())
    for (const float x : {t, t - 1e-6f, t + 1e-6f})
      if (x >= 0.0f && x <= c.end_time()) ts.push_back(x);
  std::mt19937 gen(11);
  std::uniform_real_distribution<float> u(0.0f, c.end_time());
  while (ts.size() < 600) ts.push_back(u(gen));
  return ts;
}

void write_poses(const fs::path& file, const anim::Clip& c) {
  std::string out;
  char buf[40];
  for (const float t : times_for(c)) {
    const glm::mat4 w = anim::world_matrix(c.sample(t));
    std::snprintf(buf, sizeof buf, "{\"time\": %.9g, \"world\": [", double(t));
    out += buf;
    for (int k = 0; k < 16; ++k) {
      std::snprintf(buf, sizeof buf, "%s%.9g", k ? ", " : "", double(w[k / 4][k % 4]));
      out += buf;
    }
    out += "]}\n";
  }
  std::ofstream(file, std::ios::binary) << out;
}

void sample(const fs::path& dir, const std::string& name, const assets::Mesh& mesh, const anim::Clip& clip) {
  const fs::path glb = dir / (name + ".glb");
  assets::ExportMaterial m;
  m.base_color = {0.9f, 0.9f, 0.9f, 1.0f};
  m.roughness = 0.2f;
  m.fresnel_r0 = glm::vec3(0.2f);
  assets::export_glb(glb, mesh, m, clip);
  const assets::ImportedAnimation back = assets::load_gltf_animation(glb);
  write_poses(dir / (name + ".poses.jsonl"), back.clip);
  std::printf("%s: %zu channels, %zu key times\n", glb.c_str(), back.channels, back.clip.times().size());
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: gltf_samples OUT_DIR MODEL.glb SKULL.json\n");
    return 2;
  }
  try {
    const fs::path dir = argv[1];
    fs::create_directories(dir);
    const assets::Mesh skull = assets::load_mesh(argv[2]);
    io::LoadResult r = io::load_keyframes(argv[3]);
    if (!r.ok()) throw std::runtime_error(std::string(argv[3]) + ": cannot load");
    sample(dir, "linear", skull, *r.clip);
    sample(dir, "step", skull, from_json(R"({"version": 1, "keyframes": [
      {"time": 0, "interpolation": "step", "translation": [-7, 0, 0], "scale": 0.25, "rotation": {"axis": [0, 1, 0], "degrees": 30}},
      {"time": 2, "interpolation": "step", "translation": [0, 2, 10], "scale": 0.5, "rotation": {"axis": [1, 1, 2], "degrees": 45}},
      {"time": 4, "interpolation": "step", "translation": [7, 0, 0], "scale": [0.25, 0.5, 0.3], "rotation": {"axis": [0, 1, 0], "degrees": -30}},
      {"time": 6, "interpolation": "step", "translation": [0, 1, -10], "scale": 0.5, "rotation": {"axis": [1, 0, 0], "degrees": 70}}]})"));
    sample(dir, "mixed", skull, from_json(R"({"version": 1, "loop": false, "keyframes": [
      {"time": 0, "translation": [-7, 0, 0], "scale": 0.25, "rotation": {"axis": [0, 1, 0], "degrees": 30}},
      {"time": 1.5, "interpolation": "step", "translation": [0, 2, 10], "scale": 0.5, "rotation": {"axis": [1, 1, 2], "degrees": 45}},
      {"time": 3, "translation": [7, 0, 0], "scale": 0.25, "rotation": {"axis": [0, 1, 0], "degrees": -170}},
      {"time": 5, "translation": [0, 1, -10], "scale": 0.5, "rotation": {"axis": [1, 0, 0], "degrees": 170}}]})"));
    sample(dir, "cubic", skull, cubic_clip());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gltf_samples: %s\n", e.what());
    return 1;
  }
  return 0;
}
