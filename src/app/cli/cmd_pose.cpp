// `quatskull pose`: samples the animation at given times and prints one JSON object per time, so the
// animation can be checked (and scripted) without any GPU.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "anim/clip.h"
#include "anim/compare.h"
#include "app/cli/commands.h"
#include "app/cli/pose_skinned.h"
#include "app/cli/pose_tree.h"
#include "app/core/cli_options.h"
#include "app/core/exit_codes.h"
#include "app/core/keyframes_source.h"
#include "app/core/paths.h"
#include "base/json_write.h"
#include "io/keyframes_json.h"

namespace qs::app {

namespace {

struct PoseOptions {
  std::vector<double> times;
  std::string keyframes;
  std::string animation, node;
  std::string method;  // empty: the clip's own interpolation, no angular_speed
  std::string model;   // a skinned model (.m3d, .gltf/.glb): pose its skeleton (pose_skinned.h)
  std::string skin = "lbs";
  bool joints = false, vertices = false;
};

// A skinned pose: --model, or an .m3d --keyframes (its clips live in the model). Usage errors for the
// skinned options without a model, and for a keyframes file other than the .m3d model itself.
bool skinned_pose(PoseOptions& o) {
  if (o.model.empty() && is_m3d_path(o.keyframes)) o.model = o.keyframes;
  if (o.model.empty()) {
    if (o.joints || o.vertices)
      throw CLI::ValidationError(o.joints ? "--joints" : "--vertices", "needs --model");
    return false;
  }
  if (!o.method.empty())
    throw CLI::ValidationError("--method", "is for a keyframes clip, not a skinned --model");
  if (is_m3d_path(o.model) && !o.keyframes.empty()) {
    std::error_code ec;
    if (!std::filesystem::equivalent(o.keyframes, o.model, ec))
      throw CLI::ValidationError("--keyframes",
                                 "an .m3d model plays its own clips: name the model itself or "
                                 "leave --keyframes out (got '" +
                                     o.keyframes + "')");
  }
  return true;
}

// One pose as a JSON line; `angular_speed` (rad/s) is added when given (pose --method). Numbers are
// %.9g: enough digits for every float to read back bit-identical.
std::string pose_line(float t, const anim::Pose& p, const glm::mat4& m, const float* angular_speed) {
  float world[16];
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 4; ++r) world[c * 4 + r] = m[c][r];  // column-major: column c, row r
  }
  using base::json::num;
  using base::json::numbers;
  std::vector<base::json::Field> fields = {
      {"time", num(t)},
      {"translation", numbers({p.translation.x, p.translation.y, p.translation.z})},
      {"scale", numbers({p.scale.x, p.scale.y, p.scale.z})},
      {"rotation", numbers({p.rotation.x, p.rotation.y, p.rotation.z, p.rotation.w})},
      {"world", base::json::array(world, [](float v) { return num(v); })},
  };
  if (angular_speed) fields.emplace_back("angular_speed", num(*angular_speed));
  return base::json::object(fields) + "\n";
}

// pose --method M: the rotation interpolated by M (anim/compare.h), translation and scale the clip's.
std::string method_line(const anim::Clip& clip, anim::Method m, float t) {
  anim::Pose p = clip.sample(t);
  p.rotation = anim::rotation_quat_with(clip, m, t);
  const float speed = anim::angular_speed(clip, m, t);
  return pose_line(t, p, anim::world_matrix_with(clip, m, t), &speed);
}

void add_skinned_options(CLI::App& sub, PoseOptions& o) {
  sub.add_option("--model", o.model,
                 "A skinned model (.m3d; .gltf/.glb skins, or a glTF node tree of two or more animated mesh "
                 "nodes, as render draws it): pose its skeleton with its own animation "
                 "(--animation: a clip; --node: the joint that leads each line, default joint 0)");
  sub.add_flag("--joints", o.joints,
               "With --model: add \"joints\": [{\"name\", \"parent\", \"world\": [16], \"skin\": [16]}] "
               "(skin = world x inverse bind; for .m3d Luna's final transform)");
  sub.add_flag("--vertices", o.vertices,
               "With --model: add \"vertices\": [[x,y,z], ...], the skinned positions");
  sub.add_option("--skin", o.skin,
                 "Skinning for --vertices: lbs (linear blend, default) or dqs (dual quaternion)")
      ->check(CLI::IsMember({"lbs", "dqs"}));
}

// The command: the skinned model's joints, a glTF node inside its tree, or the clip's own pose.
int run_pose(const PoseOptions& o) {
  if (!o.model.empty())
    return run_skinned_pose({o.model, o.animation, o.node, o.skin, o.joints, o.vertices, o.times});
  const std::optional<anim::Method> method = anim::parse_method(o.method);  // checked when given
  if (is_gltf_path(o.keyframes))
    if (const std::optional<int> rc =
            pose_in_tree({o.keyframes, o.animation, o.node, method, o.times}, pose_line))
      return *rc;
  const io::LoadResult r = load_any_keyframes(keyframes_path(o.keyframes), {o.animation, o.node});
  for (const io::Diagnostic& d : r.diagnostics) std::fprintf(stderr, "%s\n", d.to_string().c_str());
  if (!r.clip) return static_cast<int>(kExitBadInput);
  anim::Sampler sampler(*r.clip);  // times in the given order: forward runs take the cursor's fast path
  std::string out;
  for (double t : o.times) {
    const float tf = static_cast<float>(t);
    if (method) {
      out += method_line(*r.clip, *method, tf);
    } else {
      const anim::Pose p = sampler.sample(tf);
      out += pose_line(tf, p, anim::world_matrix(p), nullptr);
    }
  }
  std::fputs(out.c_str(), stdout);
  return std::fflush(stdout) == 0 ? static_cast<int>(kExitOk) : static_cast<int>(kExitBadInput);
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
      "With --method M the rotation between two rotation keys is interpolated by M instead (slerp, nlerp,\n"
      "lerp, euler, matrix or squad; step segments stay step), and each object also has\n"
      "  \"angular_speed\": |w| in rad/s (finite differences over 2 ms within the segment)\n"
      "\"world\" is then M's own matrix (it scales for lerp, shears for matrix) and \"rotation\" its "
      "nearest\n"
      "rotation. See docs/interpolation.md.\n"
      "With --model M (a skinned .m3d, .gltf or .glb; its clips by --animation) the fields are joint "
      "--node's (default\n"
      "joint 0) local pose and world matrix, with --joints and --vertices adding every joint's matrices\n"
      "and the skinned positions (--skin lbs|dqs). See docs/skinning.md.\n"
      "For a glTF node with parents, \"world\" is its world matrix (the parents' × its own, each parent\n"
      "moved by the animation; the other fields stay the node's own pose); --animation all plays every\n"
      "animation of the file at once (Blender writes one per object), and --node may then name any node.\n"
      "Exit codes: 0 ok, 1 bad keyframes file or model, 2 usage error.");
  c.sub->add_option("-t,--time", opt->times, "Clip time in seconds (repeat for several poses)")
      ->required()
      ->check(seconds_check());
  c.sub->add_option("-k,--keyframes", opt->keyframes,
                    "Keyframes JSON file, or a .gltf/.glb whose animation is sampled (see "
                    "docs/keyframes-format.md; default: the bundled skull.json)");
  c.sub
      ->add_option("--method", opt->method,
                   "Interpolate the rotation by METHOD (slerp, nlerp, lerp, euler, matrix, squad) and add "
                   "\"angular_speed\" (rad/s)")
      ->check(method_check());
  add_skinned_options(*c.sub, *opt);
  add_animation_options(*c.sub, opt->animation, opt->node, opt->keyframes, &opt->model,
                        [opt] { skinned_pose(*opt); });
  c.run = [opt] { return run_pose(*opt); };
  return c;
}

}  // namespace qs::app
