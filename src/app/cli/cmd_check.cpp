// `quatskull check FILE...`: validates keyframes files and reports every problem, compiler style; for a
// .gltf/.glb it first lists the file's animations, nodes and channels, then checks the selected one.
#include <array>
#include <cstdio>
#include <memory>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "anim/keyframe.h"
#include "app/cli/commands.h"
#include "app/core/cli_options.h"
#include "app/core/exit_codes.h"
#include "app/core/keyframes_source.h"
#include "assets/gltf_animation.h"
#include "assets/m3d_loader.h"
#include "io/keyframes_json.h"

namespace qs::app {

namespace {

struct CheckOptions {
  std::vector<std::string> files;
  std::string animation, node;  // for .gltf/.glb files
};

std::string plural(std::size_t n, const char* word) {
  return std::to_string(n) + " " + word + (n == 1 ? "" : "s");
}

std::string named(const char* kind, std::size_t i, const std::string& name) {
  return std::string(kind) + " " + std::to_string(i) + (name.empty() ? "" : " '" + name + "'");
}

// " (1 linear, 3 cubic)": the keys counted by their own interpolation (the one of the segment each
// starts; JSON's "interpolation", linear when absent), in the order linear, step, cubic. "" when every
// key is linear (or there are none), so the plain case reads as before.
std::string interpolation_counts(std::span<const anim::Keyframe> keys) {
  // Keyframe lists have no CubicSpline keys (anim::Clip::build refuses them).
  constexpr std::array<std::pair<anim::Interpolation, const char*>, 3> kModes = {{
      {anim::Interpolation::Linear, "linear"},
      {anim::Interpolation::Step, "step"},
      {anim::Interpolation::Cubic, "cubic"},
  }};
  std::string out;
  for (const auto& [mode, word] : kModes) {
    std::size_t n = 0;
    for (const anim::Keyframe& k : keys) n += k.interpolation == mode ? 1 : 0;
    if (mode == anim::Interpolation::Linear && n == keys.size()) return "";
    if (n > 0) out += (out.empty() ? " (" : ", ") + std::to_string(n) + " " + word;
  }
  return out + ")";
}

// What the file holds, on stdout: one line per animation and one per channel.
void list_gltf(const std::string& file, const assets::GltfAnimationSummary& s) {
  std::printf("%s: %s, %s\n", file.c_str(), plural(s.animations.size(), "animation").c_str(),
              plural(s.nodes.size(), "node").c_str());
  for (std::size_t a = 0; a < s.animations.size(); ++a) {
    const auto& an = s.animations[a];
    std::printf("  %s: %s\n", named("animation", a, an.name).c_str(),
                plural(an.channels.size(), "channel").c_str());
    for (std::size_t c = 0; c < an.channels.size(); ++c) {
      const auto& ch = an.channels[c];
      const std::string node = ch.node < 0 ? std::string("no node")
                               : std::size_t(ch.node) < s.nodes.size()
                                   ? named("node", std::size_t(ch.node), s.nodes[std::size_t(ch.node)])
                                   : "node " + std::to_string(ch.node) + " (missing)";
      std::printf("    channel %zu: %s of %s, %s, %s\n", c, ch.path.c_str(), node.c_str(),
                  ch.interpolation.c_str(), plural(ch.keys, "key").c_str());
    }
  }
}

bool check_gltf(const std::string& file, const CheckOptions& o) {
  try {
    list_gltf(file, assets::summarize_gltf_animations(file));
    const assets::ImportedAnimation a = assets::load_gltf_animation(file, {o.animation, o.node});
    for (const std::string& w : a.warnings) std::fprintf(stderr, "%s\n", w.c_str());
    std::printf("%s: ok: %s, %s: %s, %s%s, %.2f\u2013%.2f s, %s%s\n", file.c_str(),
                named("animation", a.animation_index, a.animation_name).c_str(),
                named("node", a.node_index, a.node_name).c_str(), plural(a.channels, "channel").c_str(),
                plural(a.clip.times().size(), "key time").c_str(),
                interpolation_counts(a.clip.keys()).c_str(), static_cast<double>(a.clip.start_time()),
                static_cast<double>(a.clip.end_time()), a.clip.loop() ? "loop" : "no loop",
                a.from_extras ? ", keyframes from the quatskull extras" : "");
    return true;
  } catch (const assets::LoadError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return false;
  }
}

std::string vertex_count(std::size_t n) {
  return std::to_string(n) + (n == 1 ? " vertex" : " vertices");
}

// How many vertices have 1, 2, 3 and 4 weighted influences: "4 vertices: 2 with 1 influence, 2 with 2".
std::string influence_counts(const assets::Influences& inf) {
  std::array<std::size_t, 5> by{};
  for (const glm::vec4& w : inf.weights) ++by[(w.x > 0) + (w.y > 0) + (w.z > 0) + (w.w > 0)];
  std::string out = vertex_count(inf.weights.size());
  for (std::size_t k = 1; k <= 4; ++k)
    if (by[k]) out += ", " + std::to_string(by[k]) + " with " + plural(k, "influence");
  return out;
}

// An .m3d (Luna's format): the summary line, then every bone with its parent, every clip and the
// influences per vertex.
bool check_m3d(const std::string& file) {
  try {
    const assets::M3dFile f = assets::load_m3d(file);
    const assets::SkinnedModel& m = f.model;
    for (const std::string& w : m.warnings) std::fprintf(stderr, "%s\n", w.c_str());
    std::printf("%s: ok: %s .m3d, %s, %s, %s, %s, %s\n", file.c_str(), f.skinned() ? "skinned" : "static",
                vertex_count(m.mesh.positions.size()).c_str(),
                plural(m.mesh.indices.size() / 3, "triangle").c_str(),
                plural(f.materials.size(), "material").c_str(), plural(m.skeleton.size(), "bone").c_str(),
                plural(m.animations.size(), "clip").c_str());
    for (std::size_t b = 0; b < m.skeleton.size(); ++b) {
      const anim::Joint& j = m.skeleton.joints()[b];
      std::printf("  %s: %s\n", named("bone", b, j.name).c_str(),
                  j.parent < 0 ? "root" : ("parent " + std::to_string(j.parent)).c_str());
    }
    for (const anim::SkeletalAnimation& a : m.animations) {
      std::size_t keys = 0;
      for (const anim::Clip& c : a.joints) keys += c.size();
      std::printf("  clip '%s': %.2f\u2013%.2f s, %s\n", a.name.c_str(), static_cast<double>(a.start_time()),
                  static_cast<double>(a.end_time()), plural(keys, "key").c_str());
    }
    if (f.skinned()) std::printf("  influences: %s\n", influence_counts(m.influences).c_str());
    return true;
  } catch (const assets::LoadError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return false;
  }
}

// Checks one file ("-": standard input, labelled <stdin>); true when it is valid.
bool check_json(const std::string& file) {
  io::LoadResult r;
  std::string label = file;
  if (file == "-") {
    label = "<stdin>";
    std::string text;
    char buf[65536];
    std::size_t n = 0;
    while ((n = std::fread(buf, 1, sizeof buf, stdin)) > 0 && text.size() <= io::kMaxKeyframesFileBytes)
      text.append(buf, n);
    if (text.size() > io::kMaxKeyframesFileBytes) {
      std::fprintf(stderr, "%s: larger than %ju bytes\n", label.c_str(), io::kMaxKeyframesFileBytes);
      return false;
    }
    r = io::parse_keyframes(text, label);
  } else {
    r = io::load_keyframes(file);
  }
  std::size_t errors = 0, warnings = 0;
  for (const io::Diagnostic& d : r.diagnostics) {
    std::fprintf(stderr, "%s\n", d.to_string().c_str());
    ++(d.warning ? warnings : errors);
  }
  if (!r.clip) {
    std::fprintf(stderr, "%s: %s\n", label.c_str(), plural(errors, "error").c_str());
    return false;
  }
  std::printf("%s: ok: %s%s, %.2f\u2013%.2f s, %s%s\n", label.c_str(),
              plural(r.clip->size(), "keyframe").c_str(), interpolation_counts(r.clip->keys()).c_str(),
              static_cast<double>(r.clip->start_time()), static_cast<double>(r.clip->end_time()),
              r.clip->loop() ? "loop" : "no loop",
              warnings ? (", " + plural(warnings, "warning")).c_str() : "");
  return true;
}

}  // namespace

Command add_check_command(CLI::App& app) {
  auto opt = std::make_shared<CheckOptions>();
  Command c;
  c.sub = app.add_subcommand("check",
                             "Validate keyframes JSON files (docs/keyframes-format.md); '-' reads standard\n"
                             "input. Prints a one-line summary per valid file on stdout (keys counted by\n"
                             "interpolation unless all are linear: '4 keyframes (1 linear, 3 cubic)') and\n"
                             "warnings on stderr, or every error on stderr. For a .gltf/.glb file it first\n"
                             "lists the animations, nodes and channels, then checks the animation and node\n"
                             "that --animation and --node select. For an .m3d (Luna's skinned format) it\n"
                             "lists the bones, clips and influences per vertex.\n"
                             "Exit codes: 0 all valid, 1 any invalid or unreadable, 2 usage error.");
  c.sub->add_option("FILE", opt->files, "Keyframes JSON or .gltf/.glb files ('-' for JSON on standard input)")
      ->required();
  CLI::Option* a = c.sub->add_option(
      "--animation", opt->animation,
      "For .gltf/.glb files: the animation to check, by name or index (default: the first)");
  CLI::Option* n = c.sub->add_option(
      "--node", opt->node, "For .gltf/.glb files: the node, by name or index (default: the first animated)");
  a->type_name("NAME|INDEX");
  n->type_name("NAME|INDEX");
  c.sub->parse_complete_callback([a, n, opt] {
    if (a->count() == 0 && n->count() == 0) return;
    for (const std::string& f : opt->files)
      if (!is_gltf_path(f))
        throw CLI::ValidationError(a->count() > 0 ? "--animation" : "--node",
                                   "needs a .gltf or .glb keyframes file (got '" + f + "')");
  });
  c.run = [opt] {
    bool all_ok = true;
    for (const std::string& f : opt->files)
      all_ok = (is_gltf_path(f)  ? check_gltf(f, *opt)
                : is_m3d_path(f) ? check_m3d(f)
                                 : check_json(f)) &&
               all_ok;
    std::fflush(stdout);
    return static_cast<int>(all_ok ? kExitOk : kExitBadInput);
  };
  return c;
}

}  // namespace qs::app
