// The demonstration clips installed with the program (assets/animations/, issues 21 and 22): the
// lecture's skull, two clips made to show where the interpolation methods differ, and one that turns the
// twist rig (LBS against DQS skinning) in front of the camera. The window offers them in its lab
// panel ("Clips"), `--keyframes NAME` finds them by name from any directory, and the script hook's
// F:clip=NAME picks one.
#pragma once

#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace qs::app {

struct BundledClip {
  const char* name;  // the file's stem: assets/animations/NAME.json
  const char* what;  // one line for the menu's tooltip and the docs
  // The model the clip is made for, under assets/ (the twist rig: models/twist_rig.glb), or nullptr: the
  // skull. It plays when no --model is given (bundled_model_for).
  const char* model = nullptr;
};

// In the menu's order: skull first (the default clip).
std::span<const BundledClip> bundled_clips();
// assets/animations/NAME.json under data_dir(), whether or not it exists.
std::filesystem::path bundled_clip_path(std::string_view name);
// NAME or NAME.json of a bundled clip -> its entry; nullopt for any other text.
std::optional<BundledClip> find_bundled_clip(std::string_view name_or_file);
// The clip a path names when it is one of the bundled files (same file name under data_dir()), so the
// window never writes over it; nullopt otherwise.
std::optional<BundledClip> bundled_clip_of(const std::filesystem::path& path);
// The model a --keyframes option's bundled clip is made for (its asset path), or "" when the option
// names no bundled clip or the clip has no model of its own.
std::string bundled_model_for(const std::string& keyframes_option);
// Where the window saves edits of a bundled clip: user_keyframes_copy()'s folder, NAME.json.
std::filesystem::path user_copy_of(const BundledClip& clip);

}  // namespace qs::app
