// Writes the inputs of the external checks (run_samples.py): keyframes JSON files — the shipped
// skull.json (LINEAR), an all-STEP, a STEP/LINEAR and a "cubic"-keys clip — and a glTF file with
// CUBICSPLINE tracks of different lengths (JSON has no tangents), plus for each NAME.times: the times
// to sample (key times, key times ± 1e-6, random; at least 600). `quatskull export` and `quatskull
// pose` do the rest.
//   gltf_samples OUT_DIR MODEL.glb SKULL.json
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include "assets/gltf_export.h"
#include "assets/load_mesh.h"
#include "base/format_number.h"
#include "io/keyframes_json.h"

namespace {

namespace fs = std::filesystem;
using namespace qs;

const char* const kStepJson = R"({"version": 1, "keyframes": [
  {"time": 0, "interpolation": "step", "translation": [-7, 0, 0], "scale": 0.25, "rotation": {"axis": [0, 1, 0], "degrees": 30}},
  {"time": 2, "interpolation": "step", "translation": [0, 2, 10], "scale": 0.5, "rotation": {"axis": [1, 1, 2], "degrees": 45}},
  {"time": 4, "interpolation": "step", "translation": [7, 0, 0], "scale": [0.25, 0.5, 0.3], "rotation": {"axis": [0, 1, 0], "degrees": -30}},
  {"time": 6, "interpolation": "step", "translation": [0, 1, -10], "scale": 0.5, "rotation": {"axis": [1, 0, 0], "degrees": 70}}]}
)";
const char* const kMixedJson = R"({"version": 1, "loop": false, "keyframes": [
  {"time": 0, "translation": [-7, 0, 0], "scale": 0.25, "rotation": {"axis": [0, 1, 0], "degrees": 30}},
  {"time": 1.5, "interpolation": "step", "translation": [0, 2, 10], "scale": 0.5, "rotation": {"axis": [1, 1, 2], "degrees": 45}},
  {"time": 3, "translation": [7, 0, 0], "scale": 0.25, "rotation": {"axis": [0, 1, 0], "degrees": -170}},
  {"time": 5, "translation": [0, 1, -10], "scale": 0.5, "rotation": {"axis": [1, 0, 0], "degrees": 170}}]}
)";
// "cubic" keys at uneven times (one linear segment): the export writes translation and scale as
// CUBICSPLINE (Catmull-Rom tangents) and the SQUAD rotation as LINEAR samples (gltf_export.h).
const char* const kCubicKeysJson = R"({"version": 1, "loop": false, "keyframes": [
  {"time": 0, "interpolation": "cubic", "translation": [-7, 0, 0], "scale": 0.25, "rotation": {"axis": [0, 1, 0], "degrees": 30}},
  {"time": 1.5, "interpolation": "cubic", "translation": [0, 2, 10], "scale": [0.5, 0.25, 0.75], "rotation": {"axis": [1, 1, 2], "degrees": 45}},
  {"time": 4, "interpolation": "linear", "translation": [7, 0, 0], "scale": 0.25, "rotation": {"axis": [0, 1, 0], "degrees": -30}},
  {"time": 5, "interpolation": "cubic", "translation": [0, 1, -10], "scale": 0.5, "rotation": {"axis": [1, 0, 0], "degrees": 70}},
  {"time": 8, "interpolation": "cubic", "translation": [-7, 0, 0], "scale": 0.25, "rotation": {"axis": [0, 1, 0], "degrees": 160}}]}
)";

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

// Key times, key times ± 1e-6 and random times in [0, end]: at least 600, one per line (%.9g).
void write_times(const fs::path& file, const anim::Clip& c) {
  std::vector<float> ts;
  for (const float t : c.times())
    for (const float x : {t, t - 1e-6f, t + 1e-6f})
      if (x >= 0.0f && x <= c.end_time()) ts.push_back(x);
  std::mt19937 gen(11);
  std::uniform_real_distribution<float> u(0.0f, c.end_time());
  while (ts.size() < 600) ts.push_back(u(gen));
  std::string out;
  for (const float t : ts) out += base::significant(t, base::kFloatDigits) + "\n";
  std::ofstream(file, std::ios::binary) << out;
}

void write(const fs::path& file, const std::string& text) {
  std::ofstream(file, std::ios::binary) << text;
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
    io::LoadResult skull = io::load_keyframes(argv[3]);
    if (!skull.ok()) throw std::runtime_error(std::string(argv[3]) + ": cannot load");
    write_times(dir / "linear.times", *skull.clip);
    fs::copy_file(argv[3], dir / "linear.json", fs::copy_options::overwrite_existing);
    write(dir / "step.json", kStepJson);
    write_times(dir / "step.times", from_json(kStepJson));
    write(dir / "mixed.json", kMixedJson);
    write_times(dir / "mixed.times", from_json(kMixedJson));
    write(dir / "cubic_keys.json", kCubicKeysJson);
    write_times(dir / "cubic_keys.times", from_json(kCubicKeysJson));
    // The CUBICSPLINE source is a glTF file (JSON keyframes have no tangents); `quatskull export` reads
    // its animation and writes it again with the skull.
    const anim::Clip cubic = cubic_clip();
    const assets::Mesh mesh = assets::load_mesh(argv[2]);
    write(dir / "cubic_source.glb", assets::export_glb_bytes(mesh, {}, cubic));
    write_times(dir / "cubic.times", cubic);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gltf_samples: %s\n", e.what());
    return 1;
  }
  return 0;
}
