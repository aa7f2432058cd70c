// Internals of the glTF animation importer (src/assets only): the file's animations as written (raw
// JSON: tinygltf 2.7 silently drops channels without a target node, such as KHR_animation_pointer
// ones, which would shift the channel numbers in messages), and bounds-checked accessor reads.
#pragma once

#include <nlohmann/json.hpp>

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include "anim/clip.h"
#include "assets/gltf_model.h"
#include "math/quat.h"

namespace qs::assets::gltf_anim {

struct RawChannel {
  int sampler = -1;
  int node = -1;         // -1 when the target names no node
  std::string path;      // target.path as written
  bool pointer = false;  // KHR_animation_pointer
};
struct RawSampler {
  int input = -1, output = -1;
  std::string interpolation = "LINEAR";
};
// The implicit default constructor is noexcept and calls nlohmann::json's noexcept json(nullptr), which
// cannot throw: clang-tidy 14 follows it into a throw that only other value types reach (json.hpp has
// the same NOLINT on json(nullptr)).
// NOLINTNEXTLINE(bugprone-exception-escape)
struct RawAnimation {
  std::string name;
  std::vector<RawChannel> channels;
  std::vector<RawSampler> samplers;
  nlohmann::json extras;  // null when absent
};

// The "animations" array of a .gltf's text or a .glb's JSON chunk. Throws LoadError("NAME: ...") for
// members of the wrong JSON type.
std::vector<RawAnimation> read_animations(std::string_view bytes, const std::string& name);

// Accessor reads for animation data; `what` names the accessor in messages ("FILE: animation 0: channel
// 1 (rotation of node 0): output accessor 4").
class Accessors {
 public:
  explicit Accessors(const tinygltf::Model& m) : m_(m) {}
  // SCALAR float key times: finite, the first >= 0, strictly increasing.
  std::vector<float> times(int index, const std::string& what) const;
  // VEC3 float.
  std::vector<glm::vec3> vec3s(int index, const std::string& what) const;
  // VEC4 float or normalized byte/short (signed or unsigned), decoded as glTF 2.0 §3.11 says.
  std::vector<math::Quat> quats(int index, const std::string& what) const;
  // Element count, checked against the data (0 when the index does not exist).
  std::size_t count(int index) const;
  // The same count, throwing (as the reads below would) when the accessor is not usable as `type`
  // (TINYGLTF_TYPE_*): for sizing before anything is read.
  std::size_t checked_count(int index, const std::string& what, int type) const;

  // Mesh and skin data (gltf_skin.h). MAT4 float (column-major, as glm).
  std::vector<glm::mat4> mat4s(int index, const std::string& what) const;
  // VEC2 float or normalized UNSIGNED_BYTE / UNSIGNED_SHORT (TEXCOORD_n).
  std::vector<glm::vec2> vec2s(int index, const std::string& what) const;
  // VEC4 UNSIGNED_BYTE or UNSIGNED_SHORT, not normalized (JOINTS_n).
  std::vector<std::array<std::uint16_t, 4>> joints(int index, const std::string& what) const;
  // VEC4 float or normalized UNSIGNED_BYTE / UNSIGNED_SHORT (WEIGHTS_n), as read (not checked).
  std::vector<glm::vec4> weights(int index, const std::string& what) const;
  // SCALAR UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT (primitive indices).
  std::vector<std::uint32_t> indices(int index, const std::string& what) const;

 private:
  struct View;
  View view(int index, const std::string& what, int type) const;
  template <int N>
  std::vector<glm::vec<N, float>> unorm_vectors(int index, const std::string& what, int type) const;
  const tinygltf::Model& m_;
};

// For the hierarchy importer (gltf_skin.h), with load_gltf_animation's checks and messages:
// the animation a selection names (index or name; "" the first); every channel of one animation checked
// (sampler and node exist, no KHR_animation_pointer; channels without a node add a warning); and one
// node's channels of one animation as a clip in the book's axes (paths without a channel keep the
// node's own value). Each throws LoadError("FILE: animation ...: what is wrong").
std::size_t pick_animation(const tinygltf::Model& m, const std::vector<RawAnimation>& anims,
                           const std::string& file, const std::string& selection);
void check_animation(const tinygltf::Model& m, const std::vector<RawAnimation>& anims,
                     const std::string& file, std::size_t animation, std::vector<std::string>& warnings);
anim::Clip node_clip(const tinygltf::Model& m, const std::vector<RawAnimation>& anims,
                     const std::string& file, std::size_t animation, std::size_t node);

}  // namespace qs::assets::gltf_anim

namespace qs::assets {
struct ImportedAnimation;
namespace gltf_anim {

// An exported animation's extras: {"quatskull": {"version": 1, "loop": BOOL, "keyframes": [{"time": T,
// "interpolation": "linear" | "step" | "cubic"}, ...], "keyframes_json": TEXT}} — what glTF cannot say:
// the loop flag and, for clips that are keyframe lists, each key's time and interpolation (the values are
// the channels' own) and, when given, the text of the keyframes JSON file the clip was read from (the
// author's forms: axis + degrees, one-number scales, spacing), so nothing of that file is lost.
nlohmann::json make_extras(const anim::Clip& clip, std::string_view keyframes_json = {});
// Applies an animation's extras to a clip read from its channels: the loop flag, and the keyframe list
// when the channels hold exactly those keys (a STEP key in a LINEAR channel is written as a second key
// one float step before the next key; a cubic key's SQUAD rotation as samples inside its segment); with
// that list, "keyframes_json" goes to out.keyframes_json as it is. Extras that do not fit the channels
// are ignored with a warning.
void apply_extras(const nlohmann::json& extras, ImportedAnimation& out, const std::string& label);

}  // namespace gltf_anim
}  // namespace qs::assets
