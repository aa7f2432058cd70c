#include "app/core/keyframes_source.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <sstream>

namespace qs::app {
namespace {

// "FILE: message" (LoadError, warnings) as a diagnostic with the file apart, so it prints the same.
io::Diagnostic diagnostic(const std::string& file, const std::string& text, bool warning) {
  const std::string prefix = file + ": ";
  const std::string message = text.rfind(prefix, 0) == 0 ? text.substr(prefix.size()) : text;
  return {file, 0, 0, "", message, warning};
}

bool same_key(const anim::Keyframe& a, const anim::Keyframe& b) {
  return a.time == b.time && a.translation == b.translation && a.scale == b.scale &&
         math::equal(a.rotation, b.rotation) && a.interpolation == b.interpolation;
}

}  // namespace

std::string read_keyframes_text(const std::filesystem::path& path) {
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  if (ec || size > io::kMaxKeyframesFileBytes) return "";
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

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

std::string authored_json(const std::filesystem::path& path, const anim::Clip& clip,
                          const assets::AnimationSelection& selection) {
  std::string text;
  if (!is_gltf_path(path)) {
    text = read_keyframes_text(path);
  } else {
    try {
      text = assets::load_gltf_animation(path, selection).keyframes_json;
    } catch (const assets::LoadError&) {
      return "";
    }
  }
  if (text.empty() || text.size() > io::kMaxKeyframesFileBytes) return "";
  const io::LoadResult r = io::parse_keyframes(text, path.string());
  if (!r.clip || r.clip->loop() != clip.loop() || r.clip->keys().size() != clip.keys().size() ||
      clip.keys().empty())
    return "";
  const std::span<const anim::Keyframe> a = r.clip->keys(), b = clip.keys();
  return std::equal(a.begin(), a.end(), b.begin(), same_key) ? text : "";
}

}  // namespace qs::app
