// Locating the program's data (assets, SPIR-V) relative to the executable, so quatskull runs from any
// working directory: <exe dir>/../share/quatskull both in the build tree (build/bin, build/share) and
// after `cmake --install` (PREFIX/bin, PREFIX/share).
#pragma once

#include <filesystem>
#include <string>

namespace qs::app {
std::filesystem::path data_dir();
std::filesystem::path asset_path(const std::filesystem::path& relative);  // data_dir()/assets/...
std::filesystem::path shader_dir();                                       // data_dir()/shaders
std::filesystem::path default_keyframes_path();                           // assets/animations/skull.json
// A --keyframes option's file: the option's value, default_keyframes_path() when it is empty, or the
// bundled clip (bundled_clips.h) that a bare NAME or NAME.json names when no such file is here.
std::filesystem::path keyframes_path(const std::string& option);
// Where the window saves edits when no --keyframes was given, so the bundled skull.json is never
// rewritten: $XDG_DATA_HOME/quatskull/skull.json (default ~/.local/share/quatskull/skull.json), or
// ./skull.json without a home directory.
std::filesystem::path user_keyframes_copy();
}  // namespace qs::app
