// `quatskull check FILE`: validates a keyframes file and reports every problem, compiler style; for a
// .gltf/.glb it first lists the file's animations, nodes and channels, then checks the selected one.
#include <cstdio>
#include <memory>
#include <string>

#include "app/cli/commands.h"
#include "app/core/cli_options.h"
#include "app/core/exit_codes.h"
#include "app/core/keyframes_source.h"
#include "assets/gltf_animation.h"
#include "io/keyframes_json.h"

namespace qs::app {

namespace {

struct CheckOptions {
  std::string file, animation, node;
};

std::string plural(std::size_t n, const char* word) {
  return std::to_string(n) + " " + word + (n == 1 ? "" : "s");
}

std::string named(const char* kind, std::size_t i, const std::string& name) {
  return std::string(kind) + " " + std::to_string(i) + (name.empty() ? "" : " '" + name + "'");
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

int check_gltf(const CheckOptions& o) {
  try {
    list_gltf(o.file, assets::summarize_gltf_animations(o.file));
    const assets::ImportedAnimation a = assets::load_gltf_animation(o.file, {o.animation, o.node});
    for (const std::string& w : a.warnings) std::fprintf(stderr, "%s\n", w.c_str());
    std::printf("%s: ok: %s, %s: %s, %s, %.2f\u2013%.2f s, %s%s\n", o.file.c_str(),
                named("animation", a.animation_index, a.animation_name).c_str(),
                named("node", a.node_index, a.node_name).c_str(), plural(a.channels, "channel").c_str(),
                plural(a.clip.times().size(), "key time").c_str(), static_cast<double>(a.clip.start_time()),
                static_cast<double>(a.clip.end_time()), a.clip.loop() ? "loop" : "no loop",
                a.from_extras ? ", keyframes from the quatskull extras" : "");
    return static_cast<int>(kExitOk);
  } catch (const assets::LoadError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return static_cast<int>(kExitBadInput);
  }
}

int check_json(const CheckOptions& o) {
  const io::LoadResult r = io::load_keyframes(o.file);
  std::size_t errors = 0, warnings = 0;
  for (const io::Diagnostic& d : r.diagnostics) {
    std::fprintf(stderr, "%s\n", d.to_string().c_str());
    ++(d.warning ? warnings : errors);
  }
  if (!r.clip) {
    std::fprintf(stderr, "%s: %s\n", o.file.c_str(), plural(errors, "error").c_str());
    return static_cast<int>(kExitBadInput);
  }
  std::printf("%s: ok: %s, %.2f\u2013%.2f s, %s%s\n", o.file.c_str(),
              plural(r.clip->size(), "keyframe").c_str(), static_cast<double>(r.clip->start_time()),
              static_cast<double>(r.clip->end_time()), r.clip->loop() ? "loop" : "no loop",
              warnings ? (", " + plural(warnings, "warning")).c_str() : "");
  return static_cast<int>(kExitOk);
}

}  // namespace

Command add_check_command(CLI::App& app) {
  auto opt = std::make_shared<CheckOptions>();
  Command c;
  c.sub = app.add_subcommand("check",
                             "Validate a keyframes JSON file (docs/keyframes-format.md). Prints a one-line\n"
                             "summary on stdout and warnings on stderr, or every error on stderr. For a\n"
                             ".gltf/.glb file it lists the animations, nodes and channels, then checks the\n"
                             "animation and node --animation and --node select.\n"
                             "Exit codes: 0 valid, 1 invalid or unreadable, 2 usage error.");
  c.sub->add_option("FILE", opt->file, "Keyframes JSON file, or a .gltf/.glb file")->required();
  add_animation_options(*c.sub, opt->animation, opt->node, opt->file);
  c.run = [opt] { return is_gltf_path(opt->file) ? check_gltf(*opt) : check_json(*opt); };
  return c;
}

}  // namespace qs::app
