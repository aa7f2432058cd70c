// What `quatskull render` and `quatskull bench` share: GPU options on the CLI, loading the scene's
// assets (model, textures, keyframes) with fallbacks, and running a body with a Vulkan context that
// turns "no Vulkan" into exit code 3 and validation messages into exit code 1.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "anim/clip.h"
#include "assets/image.h"
#include "gpu/context.h"
#include "render/renderer.h"
#include "render/scene.h"

namespace qs::app {

struct GpuCliOptions {
  bool validate = false;
  bool list_devices = false;
  int device = -1;
};
void add_gpu_options(CLI::App& sub, GpuCliOptions& o);

struct SceneCliOptions {
  std::string size = "800x600";
  std::uint32_t msaa = 1;
  std::string model;      // empty: assets/models/skull.glb
  std::string keyframes;  // empty: assets/animations/skull.json
};
void add_scene_options(CLI::App& sub, SceneCliOptions& o);
// "WxH" -> extent; the CLI validator has already checked the format.
VkExtent2D parse_size(const std::string& s);

struct SceneAssets {
  render::Scene scene;
  std::vector<assets::Image> textures;
  anim::Clip clip;
};
// Throws (exit 1 via main) for a model or keyframes file that cannot be used; prints notes about
// stand-ins (missing default skull or textures) to stderr.
SceneAssets load_scene_assets(const SceneCliOptions& o);

render::RendererOptions renderer_options(const SceneCliOptions& o);

// Lists devices (if asked) or creates the context and runs body(ctx). Exit codes: 3 when Vulkan or a
// suitable device is missing (one sentence on stderr); 1 when validation reported anything (after a
// "validation: N messages" line); otherwise body's result.
int run_with_gpu(const GpuCliOptions& o, const std::function<int(gpu::Context&)>& body);

}  // namespace qs::app
