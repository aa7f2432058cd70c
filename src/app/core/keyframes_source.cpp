#include "app/core/keyframes_source.h"

#include <algorithm>
#include <cctype>

namespace qs::app {
namespace {

// "FILE: message" (LoadError, warnings) as a diagnostic with the file apart, so it prints the same.
io::Diagnostic diagnostic(const std::string& file, const std::string& text, bool warning) {
  const std::string prefix = file + ": ";
  const std::string message = text.rfind(prefix, 0) == 0 ? text.substr(prefix.size()) : text;
  return {file, 0, 0, "", message, warning};
}

}  // namespace

bool is_gltf_path(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext == ".gltf" || ext == ".glb";
}

io::LoadResult load_any_keyframes(const std::filesystem::path& path,
                                  const assets::AnimationSelection& selection) {
  const std::string file = path.string();
  if (!is_gltf_path(path)) {
    if (selection.animation.empty() && selection.node.empty()) return io::load_keyframes(path);
    io::LoadResult r;
    r.diagnostics.push_back(diagnostic(
        file, "--animation and --node choose inside a .gltf or .glb file; this is a keyframes JSON file",
        false));
    return r;
  }
  io::LoadResult r;
  try {
    assets::ImportedAnimation a = assets::load_gltf_animation(path, selection);
    for (const std::string& w : a.warnings) r.diagnostics.push_back(diagnostic(file, w, true));
    r.clip = std::move(a.clip);
  } catch (const assets::LoadError& e) {
    r.diagnostics.push_back(diagnostic(file, e.what(), false));
  }
  return r;
}

}  // namespace qs::app
