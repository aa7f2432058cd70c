#include "app/core/bundled_clips.h"

#include <array>
#include <system_error>

#include "app/core/paths.h"

namespace qs::app {

namespace {
constexpr std::array kClips = {
    BundledClip{"skull", "the lecture's clip: turns of at most 75 deg per segment, the methods nearly agree"},
    BundledClip{"turns",
                "large turns (160 deg, then over the top): lerp shrinks, matrix flattens, nlerp "
                "keeps slerp's path at another pace"},
    BundledClip{"pitch",
                "pitch about x through +90 and -90 deg: euler's yaw and roll swing and the skull "
                "rolls sideways"},
    BundledClip{"twist",
                "the twist rig turning in front of the camera: its tip twists 170 deg; K switches "
                "linear blend (the tube pinches) and dual-quaternion skinning (it keeps its volume)",
                "models/twist_rig.glb"},
};
}  // namespace

std::span<const BundledClip> bundled_clips() {
  return kClips;
}

std::filesystem::path bundled_clip_path(std::string_view name) {
  return asset_path(std::filesystem::path("animations") / (std::string(name) + ".json"));
}

std::optional<BundledClip> find_bundled_clip(std::string_view name_or_file) {
  std::string_view stem = name_or_file;
  if (stem.size() > 5 && stem.substr(stem.size() - 5) == ".json") stem.remove_suffix(5);
  for (const BundledClip& c : kClips)
    if (stem == c.name) return c;
  return std::nullopt;
}

std::optional<BundledClip> bundled_clip_of(const std::filesystem::path& path) {
  const std::optional<BundledClip> c = find_bundled_clip(path.filename().string());
  if (!c || path.extension() != ".json") return std::nullopt;
  std::error_code ec;
  return std::filesystem::equivalent(path, bundled_clip_path(c->name), ec) ? c : std::nullopt;
}

std::string bundled_model_for(const std::string& keyframes_option) {
  const std::optional<BundledClip> c = bundled_clip_of(keyframes_path(keyframes_option));
  return c && c->model ? asset_path(c->model).string() : std::string();
}

std::filesystem::path user_copy_of(const BundledClip& clip) {
  return user_keyframes_copy().parent_path() / (std::string(clip.name) + ".json");
}

}  // namespace qs::app
