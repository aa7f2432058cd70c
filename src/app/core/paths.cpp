#include "app/core/paths.h"

#include <cstdlib>
#include <optional>
#include <system_error>

#include "app/core/bundled_clips.h"

namespace qs::app {

std::filesystem::path data_dir() {
  std::error_code ec;
  // /proc/self/exe resolves symlinks, so a symlinked quatskull still finds its own data.
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) return std::filesystem::path(QS_DATA_DIR_NAME);
  return exe.parent_path().parent_path() / QS_DATA_DIR_NAME;
}

std::filesystem::path asset_path(const std::filesystem::path& relative) {
  return data_dir() / "assets" / relative;
}
std::filesystem::path shader_dir() {
  return data_dir() / "shaders";
}
std::filesystem::path default_keyframes_path() {
  return asset_path("animations/skull.json");
}
std::filesystem::path keyframes_path(const std::string& option) {
  if (option.empty()) return default_keyframes_path();
  std::filesystem::path p(option);
  std::error_code ec;
  // A bare name that is no file here but a bundled clip's ("turns", "pitch.json") is that clip.
  if (!p.has_parent_path() && !std::filesystem::exists(p, ec))
    if (const std::optional<BundledClip> c = find_bundled_clip(option)) return bundled_clip_path(c->name);
  return p;
}
std::filesystem::path user_keyframes_copy() {
  const char* xdg = std::getenv("XDG_DATA_HOME");
  const char* home = std::getenv("HOME");
  if (xdg && *xdg == '/') return std::filesystem::path(xdg) / "quatskull" / "skull.json";
  if (home && *home) return std::filesystem::path(home) / ".local/share/quatskull/skull.json";
  return "skull.json";
}

}  // namespace qs::app
