// The command line's shared pieces: its defaults (one knob per line), the one check every numeric
// option goes through, and the option groups that `render`, `bench` and the window all take.
#pragma once

#include <cfloat>
#include <cstdint>
#include <functional>
#include <string>

#include <vulkan/vulkan.h>
#include <CLI/CLI.hpp>

namespace qs::app {

// --size default: the book's window is 800x600.
inline constexpr std::uint32_t kDefaultWidth = 800;
inline constexpr std::uint32_t kDefaultHeight = 600;
// Largest accepted --size side: keeps a mistyped size from allocating gigabytes.
inline constexpr std::uint32_t kMaxSide = 8192;
// `render --frames` default simulation rate: frame N shows time N / kDefaultFps (also `bench`'s rate).
inline constexpr double kDefaultFps = 60.0;
// Times are floats in the clip: a time beyond the float range cannot be played.
inline constexpr double kMaxSeconds = FLT_MAX;

enum class NumberKind { Real, Integer };

// The check of every numeric option: the text must be a number of `kind` within [min, max]. NaN, inf and
// overflowing literals (1e999) are refused in words, e.g. "expected a finite number from 1 to 10000,
// got 'nan'" (CLI11's own ranges let NaN through and print DBL_MAX with 309 digits). `name` is the
// placeholder --help shows (SECONDS, N, ...).
CLI::Validator number_check(double min, double max, NumberKind kind, std::string name);
// Clip times: any finite float, in seconds.
CLI::Validator seconds_check();
// An interpolation method of the lab (anim::parse_method): "slerp", "nlerp", "lerp", "euler", "matrix" or
// "squad"; anything else is refused with that list, e.g. "unknown method 'slurp' (did you mean 'slerp'?);
// expected one of slerp, nlerp, lerp, euler, matrix, squad".
CLI::Validator method_check();

struct GpuCliOptions {
  bool validate = false;        // --validate or --validate=sync
  bool best_practices = false;  // --validate=best-practices (validate is then true too)
  std::string validate_mode;    // the text given: "sync" or "best-practices" (sets the two above)
  bool list_devices = false;
  int device = -1;  // -1: the best suitable device
};
void add_gpu_options(CLI::App& sub, GpuCliOptions& o);

struct SceneCliOptions {
  std::string size = std::to_string(kDefaultWidth) + "x" + std::to_string(kDefaultHeight);
  std::uint32_t msaa = 1;
  std::string model;             // empty: assets/models/skull.glb
  std::string keyframes;         // empty: assets/animations/skull.json; .gltf/.glb: an animation in it
  std::string animation;         // --animation NAME|INDEX|all in a glTF keyframes file or skinned --model
  std::string skin = "lbs";      // --skin lbs|dqs: how a skinned --model is skinned
  std::string node;              // --node NAME|INDEX (empty: the first node the animation animates)
  bool no_static_cache = false;  // draw every object every frame (render::RendererOptions::static_cache)
};
void add_scene_options(CLI::App& sub, SceneCliOptions& o);
// --animation and --node, which choose inside the glTF file `keyframes` names: given with a keyframes
// file that is not .gltf/.glb (or with none) they are a usage error (exit 2). With `model` (`pose`, which
// reads skinned models) an .m3d keyframes file takes them as well (a clip and a bone), and so does no
// keyframes file when *model is an .m3d, .gltf or .glb (the model's own animations). The check is the
// sub-command's parse-complete callback (CLI11 keeps one): a command with checks of its own passes them
// as `first`, which runs before it.
void add_animation_options(CLI::App& sub, std::string& animation, std::string& node,
                           const std::string& keyframes, const std::string* model = nullptr,
                           std::function<void()> first = {});
// .m3d, in any letter case (Luna's skinned format, assets/m3d_loader.h).
bool is_m3d_path(const std::string& path);
// "WxH" -> extent; the CLI check has already accepted the text.
VkExtent2D parse_size(const std::string& s);

}  // namespace qs::app
