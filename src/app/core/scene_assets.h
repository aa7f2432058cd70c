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
// Without --model, a bundled clip made for a model of its own (bundled_clips.h: twist) brings that model,
// and an .m3d --keyframes is the model (resolved_scene).
SceneAssets load_scene_assets(const SceneCliOptions& o);

render::RendererOptions renderer_options(const SceneCliOptions& o);
// The scene options as load_scene_assets reads them: an .m3d --keyframes is the model (its clips play on
// its own skeleton, as in `pose`; --animation picks one) and the default clip places it; without a
// --model a bundled clip's own model (bundled_model_for: twist brings the twist rig). Throws
// std::runtime_error (exit 1) for an .m3d --keyframes with another --model.
SceneCliOptions resolved_scene(const SceneCliOptions& o);
// resolved_scene(o).model: "" for the skull.
std::string scene_model(const SceneCliOptions& o);
// The scene options for a clip the window opens (the Clips menu, N, a script's clip=): `start` (the
// command line's) with `keyframes` as the clip. --animation and --node are dropped when they chose
// inside the start's keyframes file (a .gltf/.glb, or an .m3d that is the model too) rather than in
// --model: the new clip has none of them, and a model would refuse them.
SceneCliOptions options_for_clip(const SceneCliOptions& start, const std::string& keyframes);

}  // namespace qs::app
