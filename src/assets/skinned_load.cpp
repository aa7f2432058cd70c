#include "assets/skinned_load.h"

#include <algorithm>
#include <cctype>
#include <string>
#include <vector>

#include "assets/gltf_skin.h"
#include "assets/m3d_loader.h"

namespace qs::assets {
namespace {

std::string lower_extension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

}  // namespace

bool is_skinned_model_path(const std::filesystem::path& path) {
  const std::string ext = lower_extension(path);
  return ext == ".m3d" || ext == ".gltf" || ext == ".glb";
}

SkinnedModel load_skinned_model(const std::filesystem::path& path, const AnimationSelection& selection) {
  const std::string ext = lower_extension(path);
  if (ext == ".m3d") return load_m3d(path).model;
  if (ext == ".gltf" || ext == ".glb") return load_gltf_skinned(path, selection);
  throw LoadError(path.string() + ": unknown skinned model format (expected .m3d, .gltf or .glb)");
}

std::size_t find_animation(const std::vector<std::string>& names, const std::string& name,
                           const std::string& file) {
  if (names.empty() && name.empty()) throw LoadError(file + ": the file has no animations");
  if (name.empty()) return 0;
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return i;
  if (std::all_of(name.begin(), name.end(), [](unsigned char c) { return std::isdigit(c); }) &&
      name.size() < 10) {
    const std::size_t i = std::stoul(name);
    if (i < names.size()) return i;
  }
  std::string list;
  for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
  throw LoadError(file + ": animation '" + name + "': not in the file (it has" +
                  (list.empty() ? std::string(" none") : ": " + list) + ")");
}

std::size_t find_animation(const SkinnedModel& model, const std::string& name, const std::string& file) {
  std::vector<std::string> names;
  for (const anim::SkeletalAnimation& s : model.animations) names.push_back(s.name);
  return find_animation(names, name, file);
}

}  // namespace qs::assets
