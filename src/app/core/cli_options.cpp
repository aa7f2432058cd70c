#include "app/core/cli_options.h"

#include "anim/compare.h"
#include "app/core/keyframes_source.h"
#include "base/format_number.h"
#include "io/suggest.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdlib>
#include <filesystem>

namespace qs::app {

namespace {

// Bounds as people write them: 1, 0.5, 1e+06, 3.40282e+38.
std::string bound(double v) {
  return base::significant(v, base::kMessageDigits);
}

std::string expectation(double min, double max, NumberKind kind) {
  const std::string s = kind == NumberKind::Integer ? "a whole number" : "a finite number";
  const double top = kind == NumberKind::Integer ? double(INT_MAX) : DBL_MAX;
  if (max >= top) return min <= -top ? s : s + " >= " + bound(min);
  if (min == -max) return s + " of magnitude at most " + bound(max);
  return s + " from " + bound(min) + " to " + bound(max);
}

// False unless `s` is entirely one number of `kind` that fits a double / long long (so nan, inf, 1e999
// and 99999999999999999999 are false).
bool parse_number(const std::string& s, NumberKind kind, double& v) {
  if (s.empty()) return false;
  char* end = nullptr;
  if (kind == NumberKind::Integer) {
    errno = 0;
    const long long i = std::strtoll(s.c_str(), &end, 10);
    v = static_cast<double>(i);
    return *end == '\0' && errno != ERANGE;
  }
  v = std::strtod(s.c_str(), &end);  // overflow gives inf; underflow a tiny number, which is fine
  return *end == '\0' && std::isfinite(v);
}

}  // namespace

CLI::Validator number_check(double min, double max, NumberKind kind, std::string name) {
  return CLI::Validator(
      [min, max, kind](std::string& s) -> std::string {
        double v = 0.0;
        if (!parse_number(s, kind, v)) return "expected " + expectation(min, max, kind) + ", got '" + s + "'";
        if (v < min || v > max)  // a number, just not one that is accepted here (e.g. --time 1e40)
          return "expected " + expectation(min, max, kind) + ", got '" + s + "' (out of range)";
        return "";
      },
      std::move(name));
}

CLI::Validator seconds_check() {
  return number_check(-kMaxSeconds, kMaxSeconds, NumberKind::Real, "SECONDS");
}

CLI::Validator method_check() {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        if (anim::parse_method(s)) return "";
        std::string list, guess;
        std::size_t best = 3;  // suggest only a near miss: at most two edits
        for (anim::Method m : anim::kAllMethods) {
          const std::string name = anim::method_name(m);
          list += (list.empty() ? "" : ", ") + name;
          const std::size_t d = io::edit_distance(s, name);
          if (d < best && 2 * d < std::max(s.size(), name.size())) best = d, guess = name;
        }
        return "unknown method '" + s + "'" + (guess.empty() ? "" : " (did you mean '" + guess + "'?)") +
               "; expected one of " + list;
      },
      "METHOD");
}

void add_gpu_options(CLI::App& sub, GpuCliOptions& o) {
  // A flag that may take a value: --validate alone is --validate=sync, as before.
  sub.add_flag(
         "--validate{sync}", o.validate_mode,
         "Enable the Khronos validation layer with synchronization validation; any message makes the "
         "command exit 1. --validate=best-practices adds the best-practices checks (AMD, NVIDIA and IMG "
         "vendor checks included); the messages on the allow-list (src/gpu/validation_allow.h) are "
         "counted, not failed")
      ->check(CLI::IsMember({"sync", "best-practices"}))
      ->each([&o](const std::string& mode) {
        o.validate = true;
        o.best_practices = mode == "best-practices";
      });
  sub.add_flag("--list-devices", o.list_devices,
               "List every Vulkan device and why it is or is not used, then exit");
  sub.add_option("--device", o.device, "Use Vulkan device N (numbered as in --list-devices)")
      ->check(number_check(0, INT_MAX, NumberKind::Integer, "N"));
}

namespace {
// "" when `s` is a size render and the window accept, otherwise what is wrong with it.
std::string size_problem(const std::string& s, std::uint32_t& w, std::uint32_t& h) {
  const std::size_t x = s.find('x');
  bool digits = x != std::string::npos && x > 0 && x + 1 < s.size();
  for (std::size_t i = 0; digits && i < s.size(); ++i) digits = i == x || (s[i] >= '0' && s[i] <= '9');
  if (!digits) return "expected WxH, e.g. 800x600, got '" + s + "'";
  std::string limits = "each side must be 1 to " + std::to_string(kMaxSide) +
                       " pixels (and even for an .mp4 or .webm video), got '" + s + "'";
  if (x > 5 || s.size() - x - 1 > 5) return limits;  // also keeps stoul below overflow
  w = static_cast<std::uint32_t>(std::stoul(s.substr(0, x)));
  h = static_cast<std::uint32_t>(std::stoul(s.substr(x + 1)));
  return w > 0 && h > 0 && w <= kMaxSide && h <= kMaxSide ? "" : limits;
}
}  // namespace

VkExtent2D parse_size(const std::string& s) {
  std::uint32_t w = 0, h = 0;
  if (!size_problem(s, w, h).empty()) throw CLI::ValidationError("--size", s);
  return {w, h};
}

void add_scene_options(CLI::App& sub, SceneCliOptions& o) {
  sub.add_option("--size", o.size, "Image size WxH (each side 1.." + std::to_string(kMaxSide) + ")")
      ->capture_default_str()
      ->check(CLI::Validator(
          [](std::string& s) -> std::string {
            std::uint32_t w, h;
            return size_problem(s, w, h);
          },
          "WxH"));
  sub.add_option("--msaa", o.msaa, "Samples per pixel: 1 or 4")
      ->capture_default_str()
      ->check(number_check(1, 4, NumberKind::Integer, ""))
      ->check(CLI::IsMember({1, 4}));
  sub.add_option("--model", o.model,
                 "Skull mesh (.glb/.gltf/.obj/skull.txt; default: the bundled skull.glb)");
  sub.add_option("-k,--keyframes", o.keyframes,
                 "Keyframes JSON, or a .gltf/.glb whose animation plays (default: the bundled "
                 "assets/animations/skull.json)");
  sub.add_flag("--no-static-cache", o.no_static_cache,
               "Draw every object every frame instead of drawing the static scene once per camera "
               "(the same pixels, slower; for comparison)");
  sub.add_option("--skin", o.skin,
                 "How a skinned --model (a glTF skin, an .m3d) is skinned in the vertex shader: lbs (linear "
                 "blend) or dqs (dual quaternions, Kavan et al. 2007)")
      ->capture_default_str()
      ->check(CLI::IsMember({"lbs", "dqs"}));
  add_animation_options(sub, o.animation, o.node, o.keyframes, &o.model);
}

bool is_m3d_path(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext == ".m3d";
}

void add_animation_options(CLI::App& sub, std::string& animation, std::string& node,
                           const std::string& keyframes, const std::string* model,
                           std::function<void()> first) {
  CLI::Option* a = sub.add_option("--animation", animation,
                                  "With a .gltf/.glb keyframes file: the animation to play, by name or index "
                                  "(default: the first)");
  CLI::Option* n = sub.add_option("--node", node,
                                  "With a .gltf/.glb keyframes file: the animated node to follow, by name or "
                                  "index (default: the first node the animation animates)");
  a->type_name("NAME|INDEX");
  n->type_name("NAME|INDEX");
  sub.parse_complete_callback([a, n, &keyframes, model, first = std::move(first)] {
    if (first) first();
    const bool skinned = model && (is_m3d_path(keyframes) ||
                                   (keyframes.empty() && (is_m3d_path(*model) || is_gltf_path(*model))));
    if ((a->count() > 0 || n->count() > 0) && !is_gltf_path(keyframes) && !skinned)
      throw CLI::ValidationError(a->count() > 0 ? "--animation" : "--node",
                                 "needs a .gltf or .glb keyframes file (got " +
                                     (keyframes.empty() ? std::string("none") : "'" + keyframes + "'") + ")");
  });
}

}  // namespace qs::app
