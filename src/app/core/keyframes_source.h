// Where an animation comes from: a keyframes JSON file (io) or an animation inside a glTF file
// (assets), told apart by the extension (.gltf, .glb). One result type for both, so every command
// reports problems the same way.
#pragma once

#include <filesystem>
#include <string>

#include "assets/gltf_animation.h"
#include "io/keyframes_json.h"

namespace qs::app {

// A file's text, "" when it cannot be read or is larger than io::kMaxKeyframesFileBytes.
std::string read_keyframes_text(const std::filesystem::path& path);

// .gltf or .glb, in any letter case.
bool is_gltf_path(const std::filesystem::path& path);

// Loads keyframes JSON, or the selected animation and node of a glTF file (assets::load_gltf_animation):
// a glTF file's refusal becomes one error diagnostic ("FILE: animation ...: what is wrong") and its
// warnings warning diagnostics. A selection given for a JSON file is an error (it has one animation).
io::LoadResult load_any_keyframes(const std::filesystem::path& path,
                                  const assets::AnimationSelection& selection = {});

// The keyframes JSON text that gives exactly `clip` (its keys bit for bit and its loop flag), in the
// author's forms: a JSON file's own text, or for a glTF file the copy a quatskull export keeps in its
// extras (assets::ImportedAnimation::keyframes_json). "" when there is none, it cannot be read (or is
// larger than io::kMaxKeyframesFileBytes) or it gives other keys (e.g. the file changed since `clip` was
// loaded, or a tool edited the channels but kept the extras). For `export` (into the extras) and the
// window's keyframe table.
std::string authored_json(const std::filesystem::path& path, const anim::Clip& clip,
                          const assets::AnimationSelection& selection = {});

}  // namespace qs::app
