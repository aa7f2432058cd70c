// The glTF animation importer (`--keyframes FILE.gltf|.glb`), tinygltf included: the bytes go through
// parse_gltf_animation, the import every command uses, as a .glb when they start with the GLB magic (the
// header's length field set to the input's size first, as in fuzz_glb) and otherwise both as .gltf text
// and as the JSON chunk of a .glb, so one corpus reaches both containers. A file it accepts must give
// what the importer promises: a clip that samples to finite poses (the stateless sample and the Sampler
// alike) at, beside, between and outside its keys and returns each key's value at its time; the same
// animation and node again when selected by the indices it reports; and, from a quatskull export's
// extras, keyframes JSON that the keyframes parser reads or refuses with diagnostics (as `export` does).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "assets/gltf_animation.h"
#include "fuzz_util.h"
#include "io/keyframes_json.h"

namespace {

using qs::fuzz::require;

constexpr const char* kBase = "/nonexistent/qs-fuzz";  // no input makes the importer read a file

bool finite(const glm::mat4& m) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      if (!std::isfinite(m[c][r])) return false;
  return true;
}

bool same(const qs::anim::Pose& a, const qs::anim::Pose& b) {
  return a.translation == b.translation && a.scale == b.scale && qs::math::equal(a.rotation, b.rotation);
}

// Key times, one float step either side, midpoints (at most 64 keys) and times outside the clip.
std::vector<float> probe_times(const qs::anim::Clip& clip) {
  const float inf = std::numeric_limits<float>::infinity();
  std::vector<float> times = {-1.0f, 0.0f, 1e30f, inf, -inf, std::numeric_limits<float>::quiet_NaN()};
  const auto keys = clip.times();
  for (std::size_t i = 0; i < keys.size() && i < 64; ++i) {
    times.insert(times.end(), {keys[i], std::nextafter(keys[i], -inf), std::nextafter(keys[i], inf)});
    if (i + 1 < keys.size()) times.push_back(keys[i] + 0.5f * (keys[i + 1] - keys[i]));
  }
  return times;
}

// Each track returns its own key values at its key times (Clip::sample's contract).
void check_keys(const qs::anim::Clip& clip) {
  const qs::anim::Tracks& t = clip.tracks();
  for (std::size_t i = 0; i < t.translation.size() && i < 64; ++i)
    require(clip.sample(t.translation.times[i]).translation == t.translation.values[i]);
  for (std::size_t i = 0; i < t.scale.size() && i < 64; ++i)
    require(clip.sample(t.scale.times[i]).scale == t.scale.values[i]);
}

void check_clip(const qs::anim::Clip& clip) {
  const auto keys = clip.times();
  for (std::size_t i = 0; i < keys.size(); ++i)
    require(std::isfinite(keys[i]) && (i == 0 || keys[i - 1] < keys[i]));
  qs::anim::Sampler sampler(clip);
  for (const float t : probe_times(clip)) {
    const qs::anim::Pose p = clip.sample(t);
    require(finite(qs::anim::world_matrix(p)));
    require(same(sampler.sample(t), p));
  }
  check_keys(clip);
}

void check_import(const std::string& bytes, const std::string& name) {
  qs::assets::ImportedAnimation a;
  try {
    a = qs::assets::parse_gltf_animation(bytes, name, kBase);
  } catch (const qs::assets::LoadError&) {
    return;
  }
  require(a.channels >= 1 && a.channels <= 3);
  require(!a.from_extras || !a.clip.keys().empty());
  check_clip(a.clip);
  // Chosen by the indices it reported, the import must find the same animation and node.
  const qs::assets::ImportedAnimation again = qs::assets::parse_gltf_animation(
      bytes, name, kBase, {std::to_string(a.animation_index), std::to_string(a.node_index)});
  require(again.animation_index == a.animation_index && again.node_index == a.node_index);
  require(again.clip.times().size() == a.clip.times().size());
  if (!a.keyframes_json.empty()) {
    const qs::io::LoadResult r = qs::io::parse_keyframes(a.keyframes_json, name);
    require(r.ok() || qs::io::has_errors(r.diagnostics));
  }
}

// The text as the JSON chunk of a GLB without a BIN chunk (spaces pad it to 4 bytes, as glTF says).
std::string as_glb(std::string json) {
  json.append((4 - json.size() % 4) % 4, ' ');
  const auto u32 = [](std::size_t v) {
    const auto x = static_cast<std::uint32_t>(v);
    return std::string(reinterpret_cast<const char*>(&x), 4);
  };
  return "glTF" + u32(2) + u32(20 + json.size()) + u32(json.size()) + "JSON" + json;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string bytes(qs::fuzz::bytes(data, size));
  if (bytes.size() >= 4 && bytes.compare(0, 4, "glTF") == 0) {
    if (bytes.size() >= 12) {
      const auto length = static_cast<std::uint32_t>(bytes.size());
      std::memcpy(bytes.data() + 8, &length, 4);
    }
    check_import(bytes, "fuzz.glb");
    return 0;
  }
  check_import(bytes, "fuzz.gltf");
  check_import(as_glb(bytes), "fuzz.glb");
  return 0;
}
