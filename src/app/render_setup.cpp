#include "app/render_setup.h"

#include <cstdio>
#include <cstdlib>

#include "app/exit_codes.h"
#include "app/paths.h"
#include "assets/load_mesh.h"
#include "assets/shapes.h"
#include "assets/textures.h"
#include "io/keyframes_json.h"
#include "render/config.h"

namespace qs::app {

void add_gpu_options(CLI::App& sub, GpuCliOptions& o) {
  sub.add_flag("--validate", o.validate,
               "Enable the Khronos validation layer with synchronization validation; any message makes the "
               "command exit 1");
  sub.add_flag("--list-devices", o.list_devices,
               "List every Vulkan device and why it is or is not used, then exit");
  sub.add_option("--device", o.device, "Use Vulkan device N (numbered as in --list-devices)")
      ->check(CLI::NonNegativeNumber);
}

namespace {
bool parse_size_text(const std::string& s, std::uint32_t& w, std::uint32_t& h) {
  const std::size_t x = s.find('x');
  if (x == std::string::npos || x == 0 || x + 1 >= s.size()) return false;
  for (std::size_t i = 0; i < s.size(); ++i)
    if (i != x && (s[i] < '0' || s[i] > '9')) return false;
  if (x > 5 || s.size() - x - 1 > 5) return false;
  w = static_cast<std::uint32_t>(std::stoul(s.substr(0, x)));
  h = static_cast<std::uint32_t>(std::stoul(s.substr(x + 1)));
  return w > 0 && h > 0 && w <= render::kMaxSide && h <= render::kMaxSide;
}
}  // namespace

VkExtent2D parse_size(const std::string& s) {
  std::uint32_t w = 0, h = 0;
  if (!parse_size_text(s, w, h)) throw CLI::ValidationError("--size", s);
  return {w, h};
}

void add_scene_options(CLI::App& sub, SceneCliOptions& o) {
  sub.add_option("--size", o.size, "Image size WxH (each side 1.." + std::to_string(render::kMaxSide) + ")")
      ->capture_default_str()
      ->check(CLI::Validator(
          [](std::string& s) -> std::string {
            std::uint32_t w, h;
            return parse_size_text(s, w, h) ? "" : "expected WxH, e.g. 800x600, got '" + s + "'";
          },
          "WxH"));
  sub.add_option("--msaa", o.msaa, "Samples per pixel: 1 or 4")
      ->capture_default_str()
      ->check(CLI::IsMember({1, 4}));
  sub.add_option("--model", o.model,
                 "Skull mesh (.glb/.gltf/.obj/skull.txt; default: the bundled skull.glb)");
  sub.add_option("--keyframes", o.keyframes,
                 "Keyframes JSON (default: the bundled assets/animations/skull.json)");
}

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

  const std::filesystem::path kf =
      o.keyframes.empty() ? default_keyframes_path() : std::filesystem::path(o.keyframes);
  std::error_code ec;
  if (o.keyframes.empty() && !std::filesystem::exists(kf, ec)) {
    a.clip = anim::default_clip();
  } else {
    io::LoadResult r = io::load_keyframes(kf);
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
  return r;
}

int run_with_gpu(const GpuCliOptions& o, const std::function<int(gpu::Context&)>& body) {
  try {
    if (o.list_devices) {
      gpu::print_devices(gpu::list_devices(o.device), stdout);
      return kExitOk;
    }
    std::shared_ptr<const std::atomic<std::uint32_t>> counter;
    int rc = kExitOk;
    {
      gpu::Context ctx({.validate = o.validate, .device_index = o.device});
      counter = ctx.validation_counter();
      rc = body(ctx);
    }  // the context is gone: destroy-time reports (leaks) are counted too
    if (o.validate) {
      const std::uint32_t n = counter->load();
      std::fprintf(stderr, "validation: %u messages\n", n);
      if (n > 0 && rc == kExitOk) rc = kExitBadInput;
    }
    return rc;
  } catch (const gpu::NoDeviceError& e) {
    std::fprintf(stderr, "quatskull: %s\n", e.what());
    return kExitNoVulkan;
  }
}

}  // namespace qs::app
