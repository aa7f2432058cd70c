// The glTF rig importer's node tree (parents before children, rest poses in the book's axes) and its
// animation (one clip per joint from the selected animation, or from all of them).
#include <algorithm>
#include <cfloat>
#include <cmath>
#include <limits>

#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>

#include "assets/gltf_rig_parts.h"
#include "base/format_number.h"

namespace qs::assets::gltf_rig {
namespace {

[[noreturn]] void fail(const std::string& file, const std::string& what) {
  throw LoadError(file + ": " + what);
}

std::string node_label(const tinygltf::Model& m, std::size_t n) {
  return "node " + std::to_string(n) + (m.nodes[n].name.empty() ? "" : " '" + m.nodes[n].name + "'");
}

// A double from the file as a float; beyond the float range it becomes NaN, which the pose checks refuse
// (converting it directly would be undefined).
float to_float(double x) {
  return std::fabs(x) <= FLT_MAX ? float(x) : std::numeric_limits<float>::quiet_NaN();
}

// Each node's parent (-1: none) from the children lists: every child exists, has one parent and is not
// its own ancestor.
std::vector<int> parents(const tinygltf::Model& m, const std::string& file) {
  const std::size_t n = m.nodes.size();
  std::vector<int> parent(n, -1);
  for (std::size_t p = 0; p < n; ++p) {
    const std::vector<int>& children = m.nodes[p].children;
    for (std::size_t k = 0; k < children.size(); ++k) {
      const std::string where = "nodes[" + std::to_string(p) + "].children[" + std::to_string(k) + "]";
      const int c = children[k];
      if (c < 0 || std::size_t(c) >= n)
        fail(file, where + ": node " + std::to_string(c) + " does not exist (the file has " +
                       std::to_string(n) + " nodes)");
      if (parent[std::size_t(c)] >= 0)
        fail(file, where + ": " + node_label(m, std::size_t(c)) + " already has a parent (node " +
                       std::to_string(parent[std::size_t(c)]) + "); a node has at most one parent");
      parent[std::size_t(c)] = int(p);
    }
  }
  // With one parent each, the walk up from any node ends at a root or comes back to a node it passed.
  std::vector<std::size_t> walk(n, 0);  // 0: not visited; s + 1: visited by the walk from node s
  for (std::size_t s = 0; s < n; ++s) {
    int x = int(s);
    while (x >= 0 && walk[std::size_t(x)] == 0) {
      walk[std::size_t(x)] = s + 1;
      x = parent[std::size_t(x)];
    }
    if (x >= 0 && walk[std::size_t(x)] == s + 1)
      fail(file, node_label(m, std::size_t(x)) +
                     " is its own ancestor (a cycle through its children); the nodes must form trees");
  }
  return parent;
}

// A node matrix as translation × rotation × scale (glTF's TRS), or refused.
anim::Pose decompose(const std::vector<double>& d, const std::string& what, const std::string& file) {
  if (d.size() != 16) fail(file, what + ".matrix: has " + std::to_string(d.size()) + " numbers, expected 16");
  glm::mat4 m;
  for (int i = 0; i < 16; ++i) m[i / 4][i % 4] = to_float(d[std::size_t(i)]);
  const auto bad = [&](const char* why) {
    fail(file, what + ".matrix: " + why + "; expected translation × rotation × scale (last row 0 0 0 1)");
  };
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      if (!std::isfinite(m[c][r])) bad("is not finite");
  if (m[0][3] != 0.0f || m[1][3] != 0.0f || m[2][3] != 0.0f || m[3][3] != 1.0f) bad("is a projection");
  anim::Pose p;
  p.translation = glm::vec3(m[3]);
  glm::mat3 r(m);
  for (int c = 0; c < 3; ++c) {
    p.scale[c] = glm::length(r[c]);
    if (!(p.scale[c] > 0.0f)) bad("has a zero scale");
    r[c] /= p.scale[c];
  }
  if (glm::determinant(r) < 0.0f) bad("mirrors (negative scales are not supported)");
  const glm::mat3 e = glm::transpose(r) * r - glm::mat3(1.0f);
  for (int c = 0; c < 3; ++c)
    for (int k = 0; k < 3; ++k)
      if (std::fabs(e[c][k]) > 1e-4f) bad("has shear");
  const glm::quat q = glm::normalize(glm::quat_cast(r));  // glm::quat is (w, x, y, z) inside
  p.rotation = {q.x, q.y, q.z, q.w};
  return p;
}

// A node's own pose in the book's axes (anim::switch_handedness on one key), checked as a rest pose.
anim::Pose rest_pose(const tinygltf::Model& m, std::size_t node, const std::string& file) {
  const tinygltf::Node& n = m.nodes[node];
  const std::string what = "nodes[" + std::to_string(node) + "]";
  anim::Pose p;
  if (!n.matrix.empty()) {
    p = decompose(n.matrix, what, file);
  } else {
    const auto d = [](const std::vector<double>& v, std::size_t i, double def) {
      return to_float(v.size() > i ? v[i] : def);
    };
    p.translation = {d(n.translation, 0, 0), d(n.translation, 1, 0), d(n.translation, 2, 0)};
    p.scale = {d(n.scale, 0, 1), d(n.scale, 1, 1), d(n.scale, 2, 1)};
    p.rotation = {d(n.rotation, 0, 0), d(n.rotation, 1, 0), d(n.rotation, 2, 0), d(n.rotation, 3, 1)};
  }
  for (int c = 0; c < 3; ++c) {
    if (!(std::fabs(p.translation[c]) <= anim::kMaxMagnitude))
      fail(file, what + ".translation: is not finite or beyond ±" + base::shortest(anim::kMaxMagnitude));
    // A mirroring scale is a valid node (quatskull's own exports have one); a skeleton refuses it
    // (anim::Skeleton::build), a node tree played by `pose` does not need to.
    if (!(p.scale[c] != 0.0f && std::fabs(p.scale[c]) <= anim::kMaxMagnitude))
      fail(file, what + ".scale: has a component that is 0, beyond ±" + base::shortest(anim::kMaxMagnitude) +
                     " or not finite (expected non-zero scales)");
  }
  const math::Quat& q = p.rotation;
  const float len = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w);
  if (!(len > 0.0f) || !std::isfinite(len))
    fail(file, what + ".rotation: is zero or not finite (expected a unit quaternion x, y, z, w)");
  p.rotation = {-q.x / len, -q.y / len, q.z / len, q.w / len};  // M·R·M, M = diag(1, 1, −1)
  p.translation.z = -p.translation.z;
  return p;
}

}  // namespace

void Budget::take(std::size_t count, std::size_t bytes_each, const std::string& what) {
  if (count <= left_ / bytes_each) {
    left_ -= count * bytes_each;
    return;
  }
  fail(file_, what + ": " + std::to_string(count) +
                  " elements would need more memory than a file of this size may take (8 times the file)");
}

void read_tree(const tinygltf::Model& m, const std::string& file, GltfRig& rig) {
  if (m.scenes.empty()) fail(file, "has no scene (expected scenes[0] listing the root nodes)");
  if (m.defaultScene >= 0 && std::size_t(m.defaultScene) >= m.scenes.size())
    fail(file, "scene: scene " + std::to_string(m.defaultScene) + " does not exist (the file has " +
                   std::to_string(m.scenes.size()) + ")");
  const std::size_t s = m.defaultScene >= 0 ? std::size_t(m.defaultScene) : 0;
  const std::vector<int> parent = parents(m, file);
  rig.joint_of_node.assign(m.nodes.size(), -1);
  std::vector<std::pair<std::size_t, int>> stack;  // (node, parent joint), pre-order
  const std::vector<int>& roots = m.scenes[s].nodes;
  for (std::size_t k = roots.size(); k-- > 0;) {
    const std::string where = "scenes[" + std::to_string(s) + "].nodes[" + std::to_string(k) + "]";
    const int r = roots[k];
    if (r < 0 || std::size_t(r) >= m.nodes.size())
      fail(file, where + ": node " + std::to_string(r) + " does not exist (the file has " +
                     std::to_string(m.nodes.size()) + " nodes)");
    if (parent[std::size_t(r)] >= 0)
      fail(file, where + ": " + node_label(m, std::size_t(r)) + " is a child of node " +
                     std::to_string(parent[std::size_t(r)]) + "; a scene lists root nodes only");
    stack.emplace_back(std::size_t(r), -1);
  }
  while (!stack.empty()) {
    const auto [node, parent_joint] = stack.back();
    stack.pop_back();
    if (rig.joint_of_node[node] >= 0)
      fail(file, "scenes[" + std::to_string(s) + "].nodes: lists " + node_label(m, node) + " twice");
    if (rig.joints.size() == anim::kMaxJoints)
      fail(file, "scenes[" + std::to_string(s) + "]: has more than " + std::to_string(anim::kMaxJoints) +
                     " nodes (the most a skeleton may have)");
    rig.joint_of_node[node] = int(rig.joints.size());
    rig.node_of_joint.push_back(node);
    rig.joints.push_back({m.nodes[node].name, parent_joint, rest_pose(m, node, file)});
    if (m.nodes[node].mesh >= 0) rig.mesh_joints.push_back(std::uint32_t(rig.joint_of_node[node]));
    const std::vector<int>& children = m.nodes[node].children;
    for (std::size_t k = children.size(); k-- > 0;)
      stack.emplace_back(std::size_t(children[k]), rig.joint_of_node[node]);
  }
}

namespace {

// The glTF animations a selection names: "" the first (none when there are none), "all" every one.
std::vector<std::size_t> selected(const tinygltf::Model& m, const std::vector<gltf_anim::RawAnimation>& anims,
                                  const std::string& file, const std::string& sel) {
  const bool named_all =
      std::any_of(anims.begin(), anims.end(), [&](const auto& a) { return a.name == sel; });
  std::vector<std::size_t> out;
  if (sel == kAllAnimations && !named_all) {
    if (anims.empty()) fail(file, "has no animations (--animation all needs at least one)");
    for (std::size_t a = 0; a < anims.size(); ++a) out.push_back(a);
  } else if (!sel.empty() || !anims.empty()) {
    out.push_back(gltf_anim::pick_animation(m, anims, file, sel));
  }
  return out;
}

}  // namespace

void read_animation(const tinygltf::Model& m, const std::vector<gltf_anim::RawAnimation>& anims,
                    const std::string& file, const AnimationSelection& selection, GltfRig& rig,
                    Budget& budget) {
  rig.animations = selected(m, anims, file, selection.animation);
  rig.animation.joints.assign(rig.joints.size(), anim::Clip());
  rig.animation.name =
      rig.animations.size() == 1 ? anims[rig.animations[0]].name : std::string(kAllAnimations);
  const gltf_anim::Accessors acc(m);
  std::vector<int> by(m.nodes.size(), -1);  // the animation that animates each node
  for (std::size_t a : rig.animations) {
    gltf_anim::check_animation(m, anims, file, a, rig.warnings);
    const std::string label =
        "animation " + std::to_string(a) + (anims[a].name.empty() ? "" : " '" + anims[a].name + "'");
    for (std::size_t c = 0; c < anims[a].channels.size(); ++c) {
      const gltf_anim::RawChannel& ch = anims[a].channels[c];
      if (ch.node < 0) continue;
      const std::size_t node = std::size_t(ch.node);
      const std::string where = label + ": channel " + std::to_string(c) + " (" + node_label(m, node) + ")";
      if (rig.joint_of_node[node] < 0) {
        rig.warnings.push_back(
            std::string(file).append(": ").append(where).append(": the node is not in the scene; ignored"));
        continue;
      }
      if (by[node] >= 0 && std::size_t(by[node]) != a)
        fail(file,
             where + ": animation " + std::to_string(by[node]) +
                 " animates this node too; with --animation all each node takes one animation's channels");
      by[node] = int(a);
      const gltf_anim::RawSampler& s = anims[a].samplers[std::size_t(ch.sampler)];
      // Times, values (3 per key for CUBICSPLINE), the constant paths' copies and the clip's tables.
      const std::string input = std::string(file).append(": ").append(where).append(": input");
      budget.take(acc.checked_count(s.input, input, TINYGLTF_TYPE_SCALAR), 192, where);
    }
  }
  for (std::size_t j = 0; j < rig.joints.size(); ++j) {
    const std::size_t node = rig.node_of_joint[j];
    if (by[node] >= 0)
      rig.animation.joints[j] = gltf_anim::node_clip(m, anims, file, std::size_t(by[node]), node);
  }
}

}  // namespace qs::assets::gltf_rig
