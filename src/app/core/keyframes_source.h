// Where an animation comes from: a keyframes JSON file (io) or an animation inside a glTF file
// (assets), told apart by the extension (.gltf, .glb). One result type for both, so every command
// reports problems the same way.
#pragma once

#include <filesystem>
#include <string>

#include "assets/gltf_animation.h"
#include "io/keyframes_json.h"

namespace qs::app {

// .gltf or .glb, in any letter case.
bool is_gltf_path(const std::filesystem::path& path);

// Loads keyframes JSON, or the selected animation and node of a glTF file (assets::load_gltf_animation):
// a glTF file's refusal becomes one error diagnostic ("FILE: animation ...: what is wrong") and its
// warnings warning diagnostics. A selection given for a JSON file is an error (it has one animation).
io::LoadResult load_any_keyframes(const std::filesystem::path& path,
                                  const assets::AnimationSelection& selection = {});

}  // namespace qs::app
