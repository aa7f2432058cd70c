// What every front end renders: the scene's assets (model, textures, keyframes) loaded with their
// fallbacks, and the renderer options the scene options ask for.
#pragma once

#include <functional>
#include <memory>
#include <span>
#include <vector>

#include "anim/clip.h"
#include "app/core/cli_options.h"
#include "app/core/skin_player.h"
#include "assets/image.h"
#include "render/renderer.h"
#include "render/scene.h"

namespace qs::app {

struct SceneAssets {
  render::Scene scene;
  std::vector<assets::Image> textures;
  anim::Clip clip;
  // A skinned --model (scene.skin set): its skeletal animation, played at the clip's time. Null: the skull.
  std::shared_ptr<SkinPlayer> skin;
  render::SkinMode skin_mode = render::SkinMode::kLbs;  // --skin
};

// The palette callback render::capture and the bench take: a.skin's palette, or unset without a skin.
std::function<std::span<const glm::mat4>(float)> palette_source(const SceneAssets& a);
// Throws (exit 1 via main) for a model or keyframes file that cannot be used; prints notes about
// stand-ins (missing default skull or textures) to stderr. A .gltf/.glb --model with a skinned mesh
// (selected animation: --animation) stands in for the skull, fitted into the default skull's box
// (skin_player.h); --animation then chooses inside the keyframes file only when that is glTF too.
// Without --model, a bundled clip made for a model of its own (bundled_clips.h: twist) brings that model.
SceneAssets load_scene_assets(const SceneCliOptions& o);

render::RendererOptions renderer_options(const SceneCliOptions& o);
// The model the scene draws: --model, else the bundled clip's own (bundled_model_for: twist brings the
// twist rig), else "" (the skull).
std::string scene_model(const SceneCliOptions& o);

}  // namespace qs::app
