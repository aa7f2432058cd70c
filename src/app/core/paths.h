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
// A --keyframes option's file: the option's value, or default_keyframes_path() when it is empty.
std::filesystem::path keyframes_path(const std::string& option);
}  // namespace qs::app
