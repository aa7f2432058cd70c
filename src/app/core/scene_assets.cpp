#include "app/core/scene_assets.h"

#include <cstdio>

#include "app/core/keyframes_source.h"
#include "app/core/paths.h"
#include "assets/load_mesh.h"
#include "assets/shapes.h"
#include "assets/textures.h"
#include "io/keyframes_json.h"

namespace qs::app {

SceneAssets load_scene_assets(const SceneCliOptions& o) {
  SceneAssets a;
  assets::Mesh skull;
  if (!o.model.empty()) {
    skull = assets::load_mesh(o.model);
  } else {
    const std::filesystem::path def = asset_path("models/skull.glb");
    std::error_code ec;
    if (std::filesystem::exists(def, ec)) {
      skull = assets::load_mesh(def);
    } else {
      // A stand-in about the skull's size (the clip scales it by 0.25).
      std::fprintf(stderr, "note: %s not found: drawing a sphere in place of the skull\n",
                   def.string().c_str());
      skull = assets::make_sphere(4.0f, 32, 16);
    }
  }
  if (skull.indices.empty())
    throw assets::LoadError((o.model.empty() ? std::string("skull") : o.model) + ": mesh has no triangles");

  const std::filesystem::path kf = keyframes_path(o.keyframes);
  std::error_code ec;
  if (o.keyframes.empty() && !std::filesystem::exists(kf, ec)) {
    a.clip = anim::default_clip();
  } else {
    io::LoadResult r = load_any_keyframes(kf, {o.animation, o.node});
    for (const io::Diagnostic& d : r.diagnostics) std::fprintf(stderr, "%s\n", d.to_string().c_str());
    if (!r.clip) throw std::runtime_error(kf.string() + ": keyframes file has errors (see above)");
    a.clip = std::move(*r.clip);
  }

  a.scene = render::make_quat_demo_scene(std::move(skull));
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

}  // namespace qs::app
