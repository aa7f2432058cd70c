// The glTF rig importer (issue 22: node trees, every node's animation, skins and their skinned mesh),
// tinygltf included: the bytes go through parse_gltf_skinned with the first animation and with "all",
// as a .glb when they start with the GLB magic (the header's length set to the input's size first) and
// otherwise both as .gltf text and as a .glb's JSON chunk. A model it accepts must hold what
// gltf_skin.h promises: parents before their children, one clip per joint in every animation, skin joints
// inside the skeleton with one inverse bind each, one influence per vertex with joints inside the skin and
// weights
// >= 0 summing to 1, triangles inside the mesh; and the skeleton jobs must run over it at times inside,
// between and outside the keys.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "anim/skeleton.h"
#include "assets/gltf_skin.h"
#include "fuzz_util.h"

namespace {

using qs::fuzz::require;

constexpr const char* kBase = "/nonexistent/qs-fuzz";  // no input makes the importer read a file

void check_model(const qs::assets::SkinnedModel& m) {
  const auto joints = m.skeleton.joints();
  for (std::size_t j = 0; j < joints.size(); ++j) require(joints[j].parent < int(j));
  for (const qs::anim::SkeletalAnimation& a : m.animations) require(a.joints.size() == joints.size());
  for (std::uint32_t j : m.skin.joints()) require(j < joints.size());
  require(m.skin.inverse_bind().size() == m.skin.size());
  const std::size_t n = m.mesh.positions.size();
  require(m.influences.joints.size() == n && m.influences.weights.size() == n);
  for (std::size_t v = 0; v < n; ++v) {
    const glm::vec4& w = m.influences.weights[v];
    require(w.x >= 0 && w.y >= 0 && w.z >= 0 && w.w >= 0 && std::fabs(w.x + w.y + w.z + w.w - 1.0f) < 1e-5f);
    for (std::uint16_t j : m.influences.joints[v]) require(j < m.skin.size());
  }
  for (std::uint32_t i : m.mesh.indices) require(i < n);
}

void run_jobs(const qs::assets::SkinnedModel& m) {
  if (m.animations.empty()) return;
  const qs::anim::SkeletalAnimation& a = m.animations.back();
  std::vector<qs::anim::Pose> locals(m.skeleton.size());
  std::vector<glm::mat4> world(m.skeleton.size()), palette(m.skin.size());
  const float inf = std::numeric_limits<float>::infinity();
  for (const float t :
       {-1.0f, a.start_time(), 0.5f * (a.start_time() + a.end_time()), a.end_time(), 1e30f, inf}) {
    qs::anim::sample_locals(m.skeleton, a, t, locals);
    qs::anim::compose_world(m.skeleton, locals, world);
    qs::anim::skin_palette(m.skin, world, palette);
  }
}

void check_import(const std::string& bytes, const std::string& name) {
  for (const char* selection : {"", "all"}) {
    try {
      const qs::assets::SkinnedModel m = qs::assets::parse_gltf_skinned(bytes, name, kBase, {selection, ""});
      check_model(m);
      run_jobs(m);
    } catch (const qs::assets::LoadError&) {
    }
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
