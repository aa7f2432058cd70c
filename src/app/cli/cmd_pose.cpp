// `quatskull pose`: samples the animation at given times and prints one JSON object per time, so the
// animation can be checked (and scripted) without any GPU.
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "anim/clip.h"
#include "app/cli/commands.h"
#include "app/core/cli_options.h"
#include "app/core/exit_codes.h"
#include "app/core/keyframes_source.h"
#include "app/core/paths.h"
#include "io/keyframes_json.h"

namespace qs::app {

namespace {

struct PoseOptions {
  std::vector<double> times;
  std::string keyframes;
  std::string animation, node;
};

// %.9g: enough digits for every float to read back bit-identical.
void put(std::string& out, float v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", static_cast<double>(v));
  out += buf;
}

void put_array(std::string& out, const float* v, int n) {
  out += '[';
  for (int i = 0; i < n; ++i) {
    if (i) out += ", ";
    put(out, v[i]);
  }
  out += ']';
}

std::string pose_line(float t, const anim::Pose& p) {
  const glm::mat4 m = anim::world_matrix(p);
  float world[16];
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 4; ++r) world[c * 4 + r] = m[c][r];  // column-major: column c, row r
  }
  const float tr[3] = {p.translation.x, p.translation.y, p.translation.z};
  const float sc[3] = {p.scale.x, p.scale.y, p.scale.z};
  const float q[4] = {p.rotation.x, p.rotation.y, p.rotation.z, p.rotation.w};
  std::string out = "{\"time\": ";
  put(out, t);
  out += ", \"translation\": ";
  put_array(out, tr, 3);
  out += ", \"scale\": ";
  put_array(out, sc, 3);
  out += ", \"rotation\": ";
  put_array(out, q, 4);
  out += ", \"world\": ";
  put_array(out, world, 16);
  out += "}\n";
  return out;
}

}  // namespace

Command add_pose_command(CLI::App& app) {
  auto opt = std::make_shared<PoseOptions>();
  Command c;
  c.sub = app.add_subcommand(
      "pose",
      "Print the animated pose at the given clip times as JSON, one object per line:\n"
      "  {\"time\", \"translation\": [x,y,z], \"scale\": [x,y,z], \"rotation\": [x,y,z,w] (quaternion),\n"
      "   \"world\": [16 numbers, column-major, column vectors: p' = M*p; translation in elements 12..14]}\n"
      "Each time is sampled exactly as given: before the first key or after the last the pose is clamped\n"
      "to that key, and the clip's loop flag is ignored (no wrapping). Numbers use %.9g.\n"
      "Exit codes: 0 ok, 1 bad keyframes file, 2 usage error.");
  c.sub->add_option("-t,--time", opt->times, "Clip time in seconds (repeat for several poses)")
      ->required()
      ->check(seconds_check());
  c.sub->add_option("-k,--keyframes", opt->keyframes,
                    "Keyframes JSON file, or a .gltf/.glb whose animation is sampled (see "
                    "docs/keyframes-format.md; default: the bundled skull.json)");
  add_animation_options(*c.sub, opt->animation, opt->node, opt->keyframes);
  c.run = [opt] {
    const io::LoadResult r = load_any_keyframes(keyframes_path(opt->keyframes), {opt->animation, opt->node});
    for (const io::Diagnostic& d : r.diagnostics) std::fprintf(stderr, "%s\n", d.to_string().c_str());
    if (!r.clip) return static_cast<int>(kExitBadInput);
    anim::Sampler sampler(*r.clip);  // times in the given order: forward runs take the cursor's fast path
    std::string out;
    for (double t : opt->times) {
      const float tf = static_cast<float>(t);
      out += pose_line(tf, sampler.sample(tf));
    }
    std::fputs(out.c_str(), stdout);
    return std::fflush(stdout) == 0 ? static_cast<int>(kExitOk) : static_cast<int>(kExitBadInput);
  };
  return c;
}

}  // namespace qs::app
