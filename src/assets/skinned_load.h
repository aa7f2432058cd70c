// Skinned model loading entry point (issue 22): picks the loader by extension. .m3d (Luna's format) is
// read by m3d_loader.h; .gltf/.glb skins are read by the glTF skin importer. Throws
// LoadError("FILE: what is wrong").
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "assets/gltf_animation.h"
#include "assets/skinned_model.h"

namespace qs::assets {

// True for the extensions load_skinned_model reads (.m3d, .gltf, .glb, any letter case).
bool is_skinned_model_path(const std::filesystem::path& path);

// The model with its skeleton, skin and every animation. `selection` is for glTF (which scene node and
// animation); an .m3d file holds its clips by name and ignores it (pick one with find_animation).
SkinnedModel load_skinned_model(const std::filesystem::path& path, const AnimationSelection& selection = {});

// The index of the animation called `name` or with that index ("0", "2": digits only), or the first
// for an empty name. Throws LoadError("FILE: animation 'X': not in the file (it has: a, b)"), "(it has
// none)" for a file without animations, "FILE: the file has no animations" for an empty name.
std::size_t find_animation(const SkinnedModel& model, const std::string& name, const std::string& file);
// The same choice among animation names (e.g. a glTF file's, from summarize_gltf_animations).
std::size_t find_animation(const std::vector<std::string>& names, const std::string& name,
                           const std::string& file);

}  // namespace qs::assets
