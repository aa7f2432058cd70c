#include "app/core/scene_assets.h"

#include <cstdio>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "app/core/bundled_clips.h"
#include "app/core/keyframes_source.h"
#include "app/core/paths.h"
#include "assets/gltf_animation.h"
#include "assets/gltf_scan.h"
#include "assets/gltf_skin.h"
#include "assets/load_mesh.h"
#include "assets/shapes.h"
#include "assets/skinned_load.h"
#include "assets/textures.h"
#include "base/read_file.h"
#include "io/keyframes_json.h"

namespace qs::app {

namespace {

// The bundled skull, or a stand-in about its size (the clip scales it by 0.25) when it is missing.
assets::Mesh default_skull(bool quiet) {
  const std::filesystem::path def = asset_path("models/skull.glb");
  std::error_code ec;
  if (std::filesystem::exists(def, ec)) return assets::load_mesh(def);
  if (!quiet)
    std::fprintf(stderr, "note: %s not found: drawing a sphere in place of the skull\n",
                 def.string().c_str());
  return assets::make_sphere(4.0f, 32, 16);
}

// Whether a glTF file's JSON has `key` (quoted): only a file with "skins" or "children" is read as a rig
// (any other stays a plain mesh, read exactly as before; the rig reader checks every node, more than the
// mesh loader). An unreadable file is left to the mesh loader's error.
bool json_has(const std::string& path, std::string_view key) {
  std::string error;
  const std::optional<std::string> bytes = base::read_regular_file(path, assets::kMaxModelFileBytes, error);
  if (!bytes) return false;
  std::string_view json = *bytes;
  if (bytes->rfind("glTF", 0) == 0) {
    const std::optional<std::string_view> chunk = assets::glb_json_chunk(*bytes, error);
    if (!chunk) return false;
    json = *chunk;
  }
  return json.find(key) != std::string_view::npos;
}

// A glTF --model as a rig: its skinned mesh, or its node tree (assets::is_node_tree: the whole scene,
// each node at its animated world); nothing for a plain mesh. A file with skins that cannot be read so
// is refused; one without (a tree the rig reader or a skeleton refuses, e.g. for a mirroring node) is
// drawn as one plain mesh, as before trees were played, with a note saying why. `chosen`: --animation
// names one of the model's own animations, which a model drawn still cannot play: refused, saying why.
std::optional<assets::SkinnedModel> load_gltf_rig_model(const std::string& path,
                                                        const assets::AnimationSelection& sel, bool chosen) {
  const bool skins = json_has(path, "\"skins\"");
  std::string still = "this model plays as one still mesh (no skin, no node tree)";
  if (skins || json_has(path, "\"children\"")) {
    try {
      const assets::GltfRig rig = assets::load_gltf_rig(path, sel);
      if (rig.skinned_node >= 0 || assets::is_node_tree(rig)) return assets::load_gltf_skinned(path, sel);
    } catch (const assets::LoadError& e) {
      if (skins) throw;
      std::string why = e.what();
      if (why.rfind(path + ": ", 0) == 0) why.erase(0, path.size() + 2);
      still = "it is not played as a node tree (" + why + ") but as one still mesh";
      if (!chosen) std::fprintf(stderr, "note: %s; not played as a node tree, drawn as one mesh\n", e.what());
    }
  }
  if (chosen)
    throw assets::LoadError(path + ": --animation " + sel.animation + ": " + still +
                            ", so it has no animation to choose");
  return std::nullopt;
}

// --animation for a glTF --model's own animations (the keyframes are not glTF) names one of them:
// else a typo would be dropped (a plain mesh never reads them; a tree the rig reader refuses is drawn
// as one mesh) and the model drawn still. Refused as assets::find_animation words it.
void require_model_animation(const SceneCliOptions& o) {
  std::vector<std::string> names;
  for (const auto& a : assets::summarize_gltf_animations(o.model).animations) names.push_back(a.name);
  if (o.animation == assets::kAllAnimations && !names.empty()) return;
  assets::find_animation(names, o.animation, o.model);
}

// An .m3d --model, or a .gltf/.glb one that plays as a rig (else nothing: it is read as a plain mesh),
// with the animation --animation names first (SkinPlayer plays the first). `chosen`: --animation is for
// the model (the keyframes are not glTF): it must name one of the model's animations, also where the
// model has none (an .m3d without clips: else a typo would be dropped and the model drawn still).
std::optional<assets::SkinnedModel> load_skinned(const SceneCliOptions& o, bool chosen) {
  if (o.model.empty() || (!is_m3d_path(o.model) && !is_gltf_path(o.model))) return std::nullopt;
  if (chosen && is_gltf_path(o.model)) require_model_animation(o);
  const assets::AnimationSelection sel{o.animation, ""};
  std::optional<assets::SkinnedModel> m = is_m3d_path(o.model) ? assets::load_skinned_model(o.model, sel)
                                                               : load_gltf_rig_model(o.model, sel, chosen);
  if (!m) return std::nullopt;
  if (!m->animations.empty() || chosen) {
    const std::size_t a = assets::find_animation(*m, o.animation, o.model);
    std::swap(m->animations.front(), m->animations[a]);
  }
  for (const std::string& w : m->warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
  return m;
}

}  // namespace

std::function<std::span<const glm::mat4>(float)> palette_source(const SceneAssets& a) {
  if (!a.skin) return nullptr;
  return [p = a.skin](float t) { return p->palette(t); };
}

SceneAssets load_scene_assets(const SceneCliOptions& given) {
  const SceneCliOptions o = resolved_scene(given);
  SceneAssets a;
  a.skin_mode = o.skin == "dqs" ? render::SkinMode::kDqs : render::SkinMode::kLbs;
  const std::filesystem::path kf = keyframes_path(o.keyframes);
  std::optional<assets::SkinnedModel> skinned = load_skinned(o, !o.animation.empty() && !is_gltf_path(kf));
  assets::Mesh skull = skinned           ? assets::Mesh{}
                       : o.model.empty() ? default_skull(false)
                                         : assets::load_mesh(o.model);
  if (!skinned && skull.indices.empty())
    throw assets::LoadError((o.model.empty() ? std::string("skull") : o.model) + ": mesh has no triangles");
  if (!skinned && o.skin != "lbs")
    std::fprintf(stderr, "note: --skin %s: the model has no skin; nothing is skinned\n", o.skin.c_str());

  std::error_code ec;
  if (o.keyframes.empty() && !std::filesystem::exists(kf, ec)) {
    a.clip = anim::default_clip();
  } else {
    // --animation chose the skinned model's animation unless the keyframes are glTF too.
    const bool for_keyframes = !skinned || is_gltf_path(kf);
    io::LoadResult r = load_any_keyframes(kf, {for_keyframes ? o.animation : "", o.node});
    for (const io::Diagnostic& d : r.diagnostics) std::fprintf(stderr, "%s\n", d.to_string().c_str());
    if (!r.clip) throw std::runtime_error(kf.string() + ": keyframes file has errors (see above)");
    a.clip = std::move(*r.clip);
  }

  if (skinned) {
    a.scene = make_skinned_scene(*skinned, default_skull(true).bounds);
    a.skin = std::make_shared<SkinPlayer>(*skinned);
  } else {
    a.scene = render::make_quat_demo_scene(std::move(skull));
  }
  std::vector<std::string> notes;
  a.textures = assets::load_textures(a.scene.textures, asset_path("textures"), notes);
  for (const std::string& n : notes) std::fprintf(stderr, "note: %s\n", n.c_str());
  return a;
}

render::RendererOptions renderer_options(const SceneCliOptions& o) {
  render::RendererOptions r;
  r.extent = parse_size(o.size);
  r.msaa = o.msaa;
  r.shader_dir = shader_dir();
  r.static_cache = !o.no_static_cache;
  return r;
}

SceneCliOptions resolved_scene(const SceneCliOptions& given) {
  SceneCliOptions o = given;
  if (is_m3d_path(o.keyframes)) {
    std::error_code ec;
    if (!o.model.empty() && !std::filesystem::equivalent(o.model, o.keyframes, ec))
      throw std::runtime_error("--keyframes " + o.keyframes +
                               ": an .m3d file plays its own clips on its own " + "model, not on --model " +
                               o.model + " (give the .m3d as --model, or leave " + "--model out)");
    o.model = o.keyframes;
    o.keyframes.clear();  // the default clip places it, as it places the skull
  }
  if (o.model.empty()) o.model = bundled_model_for(o.keyframes);
  return o;
}

std::string scene_model(const SceneCliOptions& o) {
  return resolved_scene(o).model;
}

SceneCliOptions options_for_clip(const SceneCliOptions& start, const std::string& keyframes) {
  SceneCliOptions o = start;
  o.keyframes = keyframes;
  if (keyframes != start.keyframes && (is_gltf_path(start.keyframes) || is_m3d_path(start.keyframes))) {
    o.animation.clear();
    o.node.clear();
  }
  return o;
}

}  // namespace qs::app
