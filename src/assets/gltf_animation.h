// glTF 2.0 animation import: the channels one animation has for one node, as an anim::Clip in the
// book's axes. Read through the same hardened path as glTF meshes (gltf_model.h). Exported files
// (gltf_export.h) come back exactly: their extras carry the loop flag and the keyframe list.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "anim/clip.h"
#include "assets/mesh.h"

namespace qs::assets {

// What to play: each a name or an index ("0", "2"; digits only mean an index). Empty: the first
// animation, and the first node it animates (first channel with a translation, rotation or scale path).
struct AnimationSelection {
  std::string animation;
  std::string node;
};

struct ImportedAnimation {
  anim::Clip clip;  // book axes (anim::switch_handedness); loops unless the file's extras say otherwise
  std::size_t animation_index = 0, node_index = 0;
  std::string animation_name, node_name;  // as in the file (may be empty)
  std::size_t channels = 0;               // channels of the node that were read (1 to 3)
  bool from_extras = false;               // keyframes rebuilt from a quatskull export's extras
  // With from_extras: the keyframes JSON text the export was made from, as the extras keep it ("" when
  // they have none). Not checked against the clip here (assets does not parse keyframes JSON): see
  // app::authored_json, which does.
  std::string keyframes_json;
  std::vector<std::string> warnings;  // "FILE: animation ...: what was ignored", for the caller to print
};

// Reads the selected animation of the node. Refused with LoadError("FILE: animation I 'NAME': channel C
// (PATH of node N 'NODE'): what is wrong; what was expected"): morph-target (`weights`) and
// KHR_animation_pointer channels, two channels for one path of the node, unknown paths and
// interpolations, a channel whose node or sampler does not exist, input times that are not finite,
// negative or strictly increasing, output counts other than the input's (3x for CUBICSPLINE), accessor
// types other than SCALAR float times and VEC3 float / VEC4 float-or-normalized-integer values, sparse
// accessors, accessors outside their buffer, and values the clip cannot sample finitely (non-finite,
// beyond ±anim::kMaxMagnitude, zero rotations, scales <= 0). A node the animation does not animate, and
// animated nodes given as a matrix, are refused too. Counts are checked against the buffer before
// anything is allocated. Paths the node's channels leave out keep the node's own translation,
// rotation or scale.
ImportedAnimation load_gltf_animation(const std::filesystem::path& path,
                                      const AnimationSelection& selection = {});
ImportedAnimation parse_gltf_animation(std::string_view bytes, const std::string& name,
                                       const std::filesystem::path& base_dir,
                                       const AnimationSelection& selection = {});

// What a file holds, for `quatskull check`: every animation's channels and every node's name.
struct GltfAnimationSummary {
  struct Channel {
    int node = -1;              // -1: no node (e.g. KHR_animation_pointer)
    std::string path;           // "translation", "rotation", "scale", "weights", "pointer", ...
    std::string interpolation;  // as written ("LINEAR" when absent)
    std::size_t keys = 0;       // input accessor count (0 if the accessor does not exist)
  };
  struct Animation {
    std::string name;
    std::vector<Channel> channels;
  };
  std::vector<Animation> animations;
  std::vector<std::string> nodes;
  std::vector<int> parents;  // per node: the node listing it as a child (the first one), -1 for none
  std::size_t skins = 0;
};
GltfAnimationSummary summarize_gltf_animations(const std::filesystem::path& path);

}  // namespace qs::assets
