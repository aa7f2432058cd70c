#include "app/cli/pose_skinned.h"

#include <algorithm>
#include <cctype>
#include <cstdio>

#include "anim/skeleton.h"
#include "anim/skinning.h"
#include "app/core/exit_codes.h"
#include "assets/skinned_load.h"
#include "base/json_write.h"

namespace qs::app {
namespace {

using base::json::num;

std::string matrix(const glm::mat4& m) {
  float v[16];
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) v[c * 4 + r] = m[c][r];  // column-major: column c, row r
  return base::json::array(v, [](float x) { return num(x); });
}

// The joint called `name`, or with that index (digits only); joint 0 for an empty name.
std::size_t find_joint(const anim::Skeleton& s, const std::string& name, const std::string& file) {
  if (name.empty()) return 0;
  if (const int i = s.find(name); i >= 0) return static_cast<std::size_t>(i);
  if (name.size() < 10 &&
      std::all_of(name.begin(), name.end(), [](unsigned char c) { return std::isdigit(c); }))
    if (const std::size_t i = std::stoul(name); i < s.size()) return i;
  throw assets::LoadError(file + ": --node '" + name + "': no such joint (the skeleton has " +
                          std::to_string(s.size()) + " joints, named as `check` lists them)");
}

// The evaluation of one time, in buffers sized once.
struct Evaluator {
  const assets::SkinnedModel& m;
  const anim::SkeletalAnimation& clip;
  std::vector<anim::Pose> locals;
  std::vector<glm::mat4> world, palette;
  std::vector<anim::DqsJoint> dqs;
  std::vector<glm::vec3> positions, normals;

  Evaluator(const assets::SkinnedModel& model, const anim::SkeletalAnimation& a)
      : m(model),
        clip(a),
        locals(model.skeleton.size()),
        world(model.skeleton.size()),
        palette(model.skin.size()),
        dqs(model.skin.size()),
        positions(model.mesh.positions.size()),
        normals(model.mesh.normals.size()) {}

  void at(float t, bool skin_vertices, bool dual_quaternion) {
    anim::sample_locals(m.skeleton, clip, t, locals);
    anim::compose_world(m.skeleton, locals, world);
    anim::skin_palette(m.skin, world, palette);
    if (!skin_vertices) return;
    const anim::SkinInput in{m.mesh.positions, m.mesh.normals, m.influences.joints, m.influences.weights};
    if (dual_quaternion) {
      anim::dqs_joints(palette, dqs);
      anim::skin_dqs(palette, dqs, in, positions, normals);
    } else {
      anim::skin_lbs(palette, in, positions, normals);
    }
  }
};

std::string joints_json(const Evaluator& e) {
  const std::span<const anim::Joint> joints = e.m.skeleton.joints();
  const std::span<const std::uint32_t> skin = e.m.skin.joints();
  std::string out = "[";
  for (std::size_t i = 0; i < joints.size(); ++i) {
    std::vector<base::json::Field> f = {{"name", base::json::str(joints[i].name)},
                                        {"parent", std::to_string(joints[i].parent)},
                                        {"world", matrix(e.world[i])}};
    const auto k = std::find(skin.begin(), skin.end(), static_cast<std::uint32_t>(i));
    if (k != skin.end())
      f.emplace_back("skin", matrix(e.palette[static_cast<std::size_t>(k - skin.begin())]));
    out += (i ? ", " : "") + base::json::object(f);
  }
  return out + "]";
}

std::string line(const Evaluator& e, const SkinnedPoseOptions& o, float t, std::size_t joint) {
  using base::json::numbers;
  const anim::Pose& p = e.locals[joint];
  std::vector<base::json::Field> fields = {
      {"time", num(t)},
      {"translation", numbers({p.translation.x, p.translation.y, p.translation.z})},
      {"scale", numbers({p.scale.x, p.scale.y, p.scale.z})},
      {"rotation", numbers({p.rotation.x, p.rotation.y, p.rotation.z, p.rotation.w})},
      {"world", matrix(e.world[joint])},
  };
  if (o.joints) fields.emplace_back("joints", joints_json(e));
  if (o.vertices)
    fields.emplace_back("vertices", base::json::array(e.positions, [](const glm::vec3& v) {
                          return base::json::numbers({v.x, v.y, v.z});
                        }));
  return base::json::object(fields) + "\n";
}

}  // namespace

int run_skinned_pose(const SkinnedPoseOptions& o) {
  try {
    const assets::SkinnedModel m = assets::load_skinned_model(o.model, {o.animation, o.node});
    for (const std::string& w : m.warnings) std::fprintf(stderr, "%s\n", w.c_str());
    if (m.skeleton.empty()) throw assets::LoadError(o.model + ": a static model (no bones): nothing to pose");
    const anim::SkeletalAnimation& clip = m.animations[assets::find_animation(m, o.animation, o.model)];
    const std::size_t joint = find_joint(m.skeleton, o.node, o.model);
    Evaluator e(m, clip);
    std::string out;
    for (double t : o.times) {
      const float tf = static_cast<float>(t);
      e.at(tf, o.vertices, o.skin == "dqs");
      out += line(e, o, tf, joint);
    }
    std::fputs(out.c_str(), stdout);
  } catch (const assets::LoadError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return static_cast<int>(kExitBadInput);
  }
  return std::fflush(stdout) == 0 ? static_cast<int>(kExitOk) : static_cast<int>(kExitBadInput);
}

}  // namespace qs::app
