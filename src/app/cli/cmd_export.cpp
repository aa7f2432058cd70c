// `quatskull export`: the skull mesh (or --model), its material and the animation (keyframes JSON or
// another glTF file's animation) as one GLB in glTF's axes, for any glTF viewer; quatskull plays it back
// with `render --model OUT.glb --keyframes OUT.glb`. The file layout is assets/gltf_export.h's.
#include <cstdio>
#include <memory>
#include <string>

#include "app/cli/commands.h"
#include "app/core/cli_options.h"
#include "app/core/exit_codes.h"
#include "app/core/keyframes_source.h"
#include "app/core/paths.h"
#include "app/core/scene_assets.h"
#include "assets/gltf_export.h"
#include "assets/gltf_skin.h"
#include "assets/load_mesh.h"
#include "assets/skinned_load.h"

namespace qs::app {

namespace {

struct ExportOptions {
  SceneCliOptions scene;
  std::string out;
};

const char* interpolation_name(const anim::Clip& clip, anim::Path p) {
  const auto& modes = p == anim::Path::Rotation ? clip.tracks().rotation.interpolation
                      : p == anim::Path::Scale  ? clip.tracks().scale.interpolation
                                                : clip.tracks().translation.interpolation;
  if (modes.empty()) return "constant";
  if (p == anim::Path::Rotation && clip.tracks().rotation.has(anim::Interpolation::Cubic))
    return "LINEAR sampled from SQUAD";
  return modes.front() == anim::Interpolation::CubicSpline ? "CUBICSPLINE"
         : modes.front() == anim::Interpolation::Step      ? "STEP"
                                                           : "LINEAR";
}

int run_export(const ExportOptions& o) {
  const SceneCliOptions so = resolved_scene(o.scene);  // the model an .m3d or bundled --keyframes brings
  SceneAssets a = load_scene_assets(so);
  const render::Scene& s = a.scene;
  std::size_t item = 0;
  while (item < s.items.size() && !s.items[item].animated) ++item;
  if (item == s.items.size()) throw std::runtime_error("export: the scene has no animated item");
  // A glTF node tree is drawn as a skin over node-space vertices; its export stays the scene merged at
  // rest by the mesh loader, as before trees were played. An .m3d's scene mesh may be rewound for the
  // book's mirrored placement (app::wind_for_world), which the export does not carry: its file's own
  // triangles go out.
  const bool tree = a.skin && is_gltf_path(so.model) &&
                    assets::is_node_tree(assets::load_gltf_rig(so.model, {so.animation, ""}));
  const assets::Mesh rest = tree                    ? assets::load_mesh(so.model)
                            : is_m3d_path(so.model) ? assets::load_skinned_model(so.model).mesh
                                                    : assets::Mesh{};
  const assets::Mesh& mesh = tree || is_m3d_path(so.model) ? rest : s.meshes[s.items[item].mesh];
  const render::Material& m = s.materials[s.items[item].material];
  assets::ExportMaterial mat;
  mat.name = m.name;
  mat.base_color = m.albedo;
  mat.roughness = m.roughness;
  mat.fresnel_r0 = m.fresnel_r0;
  // The keyframes file's own text goes into the extras too, so that its forms survive the round trip.
  const std::string json = authored_json(keyframes_path(so.keyframes), a.clip, {so.animation, so.node});
  assets::export_glb(o.out, mesh, mat, a.clip, {}, json);
  std::printf(
      "%s: wrote %zu vertices, %zu triangles, material '%s', animation 'skull' (translation %s, rotation %s, "
      "scale %s; %zu key times, %.2f\u2013%.2f s%s)\n",
      o.out.c_str(), mesh.positions.size(), mesh.indices.size() / 3, mat.name.c_str(),
      interpolation_name(a.clip, anim::Path::Translation), interpolation_name(a.clip, anim::Path::Rotation),
      interpolation_name(a.clip, anim::Path::Scale), a.clip.times().size(),
      static_cast<double>(a.clip.start_time()), static_cast<double>(a.clip.end_time()),
      json.empty() ? "" : "; the keyframes file's text in extras");
  return static_cast<int>(kExitOk);
}

}  // namespace

Command add_export_command(CLI::App& app) {
  auto opt = std::make_shared<ExportOptions>();
  Command c;
  c.sub = app.add_subcommand(
      "export",
      "Write one GLB (glTF 2.0, binary) with the skull mesh, its material and the animation as three\n"
      "channels (translation, rotation, scale) in the clip's interpolation, converted to glTF's axes\n"
      "(right-handed, +Z toward the viewer). The loop flag, the keyframe list and the keyframes file's\n"
      "text go in the animation's extras, so `render --model OUT.glb --keyframes OUT.glb` plays exactly\n"
      "the same and the window's keyframe table shows the keys as written. Written atomically.\n"
      "See docs/keyframes-format.md. Exit codes: 0 ok, 1 bad input or the file cannot be written,\n"
      "2 usage error.");
  c.sub->add_option("-o,--out", opt->out, "The GLB file to write")
      ->required()
      ->check(CLI::Validator(
          [](std::string& s) -> std::string {
            const std::size_t n = s.size();
            const bool glb = n > 4 && (s.compare(n - 4, 4, ".glb") == 0 || s.compare(n - 4, 4, ".GLB") == 0);
            return glb ? "" : "the output is a binary glTF file: its name must end in .glb, got '" + s + "'";
          },
          "FILE.glb"));
  c.sub->add_option("--model", opt->scene.model,
                    "Mesh (.glb/.gltf/.obj/skull.txt; default: the bundled skull.glb)");
  c.sub->add_option("-k,--keyframes", opt->scene.keyframes,
                    "Keyframes JSON, or a .gltf/.glb whose animation is exported (default: the bundled "
                    "assets/animations/skull.json)");
  add_animation_options(*c.sub, opt->scene.animation, opt->scene.node, opt->scene.keyframes);
  c.run = [opt] { return run_export(*opt); };
  return c;
}

}  // namespace qs::app
