// What every front end renders: the scene's assets (model, textures, keyframes) loaded with their
// fallbacks, and the renderer options the scene options ask for.
#pragma once

#include <vector>

#include "anim/clip.h"
#include "app/core/cli_options.h"
#include "assets/image.h"
#include "render/renderer.h"
#include "render/scene.h"

namespace qs::app {

struct SceneAssets {
  render::Scene scene;
  std::vector<assets::Image> textures;
  anim::Clip clip;
};
// Throws (exit 1 via main) for a model or keyframes file that cannot be used; prints notes about
// stand-ins (missing default skull or textures) to stderr.
SceneAssets load_scene_assets(const SceneCliOptions& o);

render::RendererOptions renderer_options(const SceneCliOptions& o);

}  // namespace qs::app
