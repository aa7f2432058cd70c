// The glTF rig importer's skin (joints, inverse binds in the book's axes) and skinned mesh (positions,
// normals, UVs, JOINTS_0 / WEIGHTS_0 and JOINTS_1 / WEIGHTS_1 renormalised), the primitive reader it shares
// with node trees (gltf_scene_tree.cpp), and the entry points of gltf_skin.h.
#include "assets/gltf_skin.h"

#include <cmath>

#include "assets/gltf_rig_parts.h"
#include "assets/mesh_utils.h"
#include "base/format_number.h"

namespace qs::assets {
namespace gltf_rig {
namespace {

[[noreturn]] void fail(const std::string& file, const std::string& what) {
  throw LoadError(file + ": " + what);
}

// S·M·S with S = diag(1, 1, −1, 1): a glTF-axes matrix in the book's axes (see anim/handedness.h).
glm::mat4 mirror_z(glm::mat4 m) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      if ((c == 2) != (r == 2)) m[c][r] = -m[c][r];
  return m;
}

std::vector<glm::mat4> inverse_binds(const tinygltf::Model& m, const tinygltf::Skin& s,
                                     const std::string& what, const std::string& file, Budget& budget) {
  const std::size_t n = s.joints.size();
  if (s.inverseBindMatrices < 0) return std::vector<glm::mat4>(n, glm::mat4(1.0f));
  const gltf_anim::Accessors acc(m);
  const std::string field = what + ".inverseBindMatrices";
  const std::size_t count = acc.checked_count(s.inverseBindMatrices, file + ": " + field, TINYGLTF_TYPE_MAT4);
  if (count != n)
    fail(file, field + ": accessor " + std::to_string(s.inverseBindMatrices) + " has " +
                   std::to_string(count) + " matrices, expected " + std::to_string(n) + " (one per joint)");
  budget.take(n, sizeof(glm::mat4), field);
  std::vector<glm::mat4> ib = acc.mat4s(s.inverseBindMatrices, file + ": " + field);
  for (std::size_t k = 0; k < n; ++k) {
    bool finite = true;
    for (int i = 0; i < 16; ++i) finite = finite && std::isfinite(ib[k][i / 4][i % 4]);
    const float det = finite ? glm::determinant(ib[k]) : 0.0f;
    if (!finite || !(std::fabs(double(det)) > 1e-12))
      fail(file,
           field + "[" + std::to_string(k) + "]: " +
               (finite ? "is not invertible (determinant " + base::shortest(det) + ")" : "is not finite") +
               "; expected the inverse of the joint's bind matrix");
    ib[k] = mirror_z(ib[k]);
  }
  return ib;
}

using Joints4 = std::array<std::uint16_t, 4>;

[[noreturn]] void bad_influence(const std::string& file, const std::string& what, std::size_t vertex,
                                const std::string& attr, int k, const std::string& why) {
  std::string at = what + " vertex " + std::to_string(vertex) + " " + attr;
  if (k >= 0) at.append("[").append(std::to_string(k)).append("]");
  fail(file, at.append(": ").append(why));
}

// One vertex's set `set` of 4 influences (JOINTS_<set> / WEIGHTS_<set>) checked: weights finite and
// >= 0, each joint with a weight above 0 inside the skin; unused slots get joint 0. Returns the sum.
float check_influences(Joints4& j, const glm::vec4& w, std::size_t skin_size, std::size_t vertex, int set,
                       const std::string& what, const std::string& file) {
  // Messages are made only for a refusal: this runs once per vertex.
  const auto attr = [set](const char* name) { return name + std::to_string(set); };
  float sum = 0.0f;
  for (int k = 0; k < 4; ++k) {
    const std::size_t ks = std::size_t(k);
    if (!std::isfinite(w[k])) bad_influence(file, what, vertex, attr("WEIGHTS_"), k, "is not finite");
    if (w[k] < 0.0f)
      bad_influence(file, what, vertex, attr("WEIGHTS_"), k, base::shortest(w[k]) + " is negative");
    if (w[k] == 0.0f) j[ks] = 0;
    if (j[ks] >= skin_size)
      bad_influence(file, what, vertex, attr("JOINTS_"), k,
                    "joint " + std::to_string(j[ks]) + " (weight " + base::shortest(w[k]) +
                        ") is not in the skin (" + std::to_string(skin_size) + " joints)");
    sum += w[k];
  }
  return sum;
}

// Renormalises the kept weights `w` by `kept` (their sum), refusing a sum of 0 over every set.
void renormalise(glm::vec4& w, float kept, float total, std::size_t vertex, const char* attrs,
                 const std::string& what, const std::string& file) {
  if (!(total > 0.0f) || !std::isfinite(total))
    bad_influence(file, what, vertex, attrs, -1,
                  "the weights sum to " + base::shortest(total) + "; expected weights summing to 1");
  w /= kept;
}

// One vertex's influences checked and renormalised: weights finite and >= 0, summing to more than 0, and
// each joint with a weight above 0 inside the skin; unused slots get joint 0.
void influence(Joints4& j, glm::vec4& w, std::size_t skin_size, std::size_t vertex, const std::string& what,
               const std::string& file) {
  const float sum = check_influences(j, w, skin_size, vertex, 0, what, file);
  renormalise(w, sum, sum, vertex, "WEIGHTS_0", what, file);
}

// Vertices with more than 4 influences (JOINTS_1 / WEIGHTS_1), for the file's one warning.
struct Dropped {
  std::size_t vertices = 0;  // vertices that lost an influence whose weight was above 0
  std::size_t seen = 0;      // vertices that had a second set
  float largest = 0.0f;      // the largest weight lost, as a share of its vertex's total
  std::string where;         // where that was: "meshes[0].primitives[0] vertex 17"
};

// Eight influences (j, w: set 0; j1, w1: set 1) into the 4 largest weights in j, w (among equal ones
// set 0's first, in slot order), checked and renormalised; what was lost goes into `dropped`.
void merge_influences(Joints4& j, glm::vec4& w, Joints4 j1, const glm::vec4& w1, std::size_t skin_size,
                      std::size_t vertex, const std::string& what, const std::string& file,
                      Dropped& dropped) {
  const float total = check_influences(j, w, skin_size, vertex, 0, what, file) +
                      check_influences(j1, w1, skin_size, vertex, 1, what, file);
  std::array<std::pair<float, std::uint16_t>, 8> all{};
  for (std::size_t k = 0; k < 4; ++k) {
    all[k] = {w[int(k)], j[k]};
    all[k + 4] = {w1[int(k)], j1[k]};
  }
  std::stable_sort(all.begin(), all.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  float kept = 0.0f;
  for (std::size_t k = 0; k < 4; ++k) {
    w[int(k)] = all[k].first;
    j[k] = all[k].second;
    kept += all[k].first;
  }
  renormalise(w, kept, total, vertex, "WEIGHTS_0/WEIGHTS_1", what, file);
  ++dropped.seen;
  if (!(all[4].first > 0.0f)) return;
  ++dropped.vertices;
  if (all[4].first / total > dropped.largest) {
    dropped.largest = all[4].first / total;
    dropped.where = what + " vertex " + std::to_string(vertex);
  }
}

// The file's one warning about influences beyond 4 per vertex (when some vertex lost one).
std::string dropped_warning(const std::string& file, const Dropped& d) {
  return file + ": " + std::to_string(d.vertices) + " of " + std::to_string(d.seen) +
         " vertices with JOINTS_1/WEIGHTS_1 have more than 4 influences: each keeps its 4 largest weights, "
         "renormalised; the largest weight dropped is " +
         base::significant(d.largest, 3) + " of its vertex's total (" + d.where + ")";
}

// A primitive's JOINTS_0 / WEIGHTS_0 and, when it has them, JOINTS_1 / WEIGHTS_1 (more than 4 influences:
// each vertex keeps its 4 largest, merge_influences), `n` of each, checked and renormalised.
void read_influences(const tinygltf::Model& m, const tinygltf::Primitive& p, const std::string& what,
                     const std::string& file, std::size_t n, std::size_t skin_size, std::vector<Joints4>& js,
                     std::vector<glm::vec4>& ws, Dropped& dropped) {
  const gltf_anim::Accessors acc(m);
  const std::string at = file + ": " + what;
  const auto read = [&](int set, std::vector<Joints4>& j, std::vector<glm::vec4>& w) {
    const std::string jn = "JOINTS_" + std::to_string(set), wn = "WEIGHTS_" + std::to_string(set);
    const int ja = attribute(p, jn.c_str()), wa = attribute(p, wn.c_str());
    if (ja < 0 || wa < 0)
      fail(file, what + ": has no " + (ja < 0 ? jn : wn) + " attribute (" +
                     (set == 0 ? std::string("a skinned mesh needs JOINTS_0 and WEIGHTS_0")
                               : std::string("JOINTS_1 and WEIGHTS_1 go together")) +
                     ")");
    j = acc.joints(ja, at + " " + jn);
    w = acc.weights(wa, at + " " + wn);
    const auto same_count = [&](std::size_t count, const std::string& name) {
      if (count != n)
        fail(file, what + " " + name + ": has " + std::to_string(count) + " elements, expected " +
                       std::to_string(n) + " (one per POSITION)");
    };
    same_count(j.size(), jn);
    same_count(w.size(), wn);
  };
  read(0, js, ws);
  if (attribute(p, "JOINTS_1") < 0 && attribute(p, "WEIGHTS_1") < 0) {
    for (std::size_t v = 0; v < n; ++v) influence(js[v], ws[v], skin_size, v, what, file);
    return;
  }
  std::vector<Joints4> js1;
  std::vector<glm::vec4> ws1;
  read(1, js1, ws1);
  for (std::size_t v = 0; v < n; ++v)
    merge_influences(js[v], ws[v], js1[v], ws1[v], skin_size, v, what, file, dropped);
}
// One skinned primitive's influences (read_influences), appended to rig.influences (read_skin then
// appends its geometry with append_primitive).
void append_influences(const tinygltf::Model& m, const tinygltf::Primitive& p, const std::string& what,
                       const std::string& file, GltfRig& rig, Dropped& dropped) {
  if (p.mode != TINYGLTF_MODE_TRIANGLES)
    fail(file, what + ".mode: " + std::to_string(p.mode) + " is not supported, only TRIANGLES (4)");
  const int pos = attribute(p, "POSITION");
  if (pos < 0) fail(file, what + ": has no POSITION attribute");
  const std::size_t n =
      gltf_anim::Accessors(m).checked_count(pos, file + ": " + what + " POSITION", TINYGLTF_TYPE_VEC3);
  std::vector<Joints4> js;
  std::vector<glm::vec4> ws;
  read_influences(m, p, what, file, n, rig.skin_joints.size(), js, ws, dropped);
  rig.influences.joints.insert(rig.influences.joints.end(), js.begin(), js.end());
  rig.influences.weights.insert(rig.influences.weights.end(), ws.begin(), ws.end());
}

}  // namespace

int attribute(const tinygltf::Primitive& p, const char* name) {
  const auto it = p.attributes.find(name);
  return it == p.attributes.end() ? -1 : it->second;
}

void reserve_primitive(const tinygltf::Model& m, const tinygltf::Primitive& p, const std::string& what,
                       const std::string& file, Budget& budget) {
  const gltf_anim::Accessors acc(m);
  const int pos = attribute(p, "POSITION");
  if (pos < 0) fail(file, what + ": has no POSITION attribute");
  const std::string at = file + ": " + what;
  const std::size_t n = acc.checked_count(pos, at + " POSITION", TINYGLTF_TYPE_VEC3);
  const std::size_t ni =
      p.indices >= 0 ? acc.checked_count(p.indices, at + " indices", TINYGLTF_TYPE_SCALAR) : n;
  // Positions, normals, UVs and influences twice over (read, then appended), a second set of
  // influences once, and the indices.
  const bool second = attribute(p, "JOINTS_1") >= 0 || attribute(p, "WEIGHTS_1") >= 0;
  budget.take(n, std::size_t{2} * (12 + 12 + 8 + 8 + 16) + (second ? 24 : 0), what + " vertices");
  budget.take(ni, 8, what + " indices");
}

std::size_t append_primitive(const tinygltf::Model& m, const tinygltf::Primitive& p, const std::string& what,
                             const std::string& file, Mesh& mesh) {
  if (p.mode != TINYGLTF_MODE_TRIANGLES)
    fail(file, what + ".mode: " + std::to_string(p.mode) + " is not supported, only TRIANGLES (4)");
  const int pos = attribute(p, "POSITION"), nrm = attribute(p, "NORMAL"), uv = attribute(p, "TEXCOORD_0");
  if (pos < 0) fail(file, what + ": has no POSITION attribute");
  const gltf_anim::Accessors acc(m);
  const std::string at = file + ": " + what;
  Mesh prim;
  prim.positions = acc.vec3s(pos, at + " POSITION");
  const std::size_t n = prim.positions.size();
  const auto same_count = [&](std::size_t count, const char* attr) {
    if (count != n)
      fail(file, what + " " + attr + ": has " + std::to_string(count) + " elements, expected " +
                     std::to_string(n) + " (one per POSITION)");
  };
  if (nrm >= 0) prim.normals = acc.vec3s(nrm, at + " NORMAL");
  if (nrm >= 0) same_count(prim.normals.size(), "NORMAL");
  if (uv >= 0) prim.uvs = acc.vec2s(uv, at + " TEXCOORD_0");
  if (uv >= 0) same_count(prim.uvs.size(), "TEXCOORD_0");
  if (p.indices >= 0) {
    prim.indices = acc.indices(p.indices, at + " indices");
  } else {
    for (std::size_t i = 0; i < n; ++i) prim.indices.push_back(std::uint32_t(i));
  }
  if (prim.indices.size() % 3 != 0)
    fail(file, what + " indices: the count is not a multiple of 3 (triangles)");
  const std::size_t base = mesh.positions.size();
  if (base + n > 0xFFFFFFFFull) fail(file, what + ": more vertices than 32-bit indices can address");
  for (std::size_t t = 0; t < prim.indices.size(); ++t) {
    if (prim.indices[t] >= n)
      fail(file, what + " indices[" + std::to_string(t) + "]: vertex " + std::to_string(prim.indices[t]) +
                     " does not exist (" + std::to_string(n) + " vertices)");
    // The mirror turns counter-clockwise into clockwise: swap each triangle's last two corners.
    const std::size_t src = t % 3 == 0 ? t : t % 3 == 1 ? t + 1 : t - 1;
    mesh.indices.push_back(std::uint32_t(base + prim.indices[src]));
  }
  for (glm::vec3 v : prim.positions) mesh.positions.emplace_back(v.x, v.y, -v.z);
  for (glm::vec3 v : prim.normals) mesh.normals.emplace_back(v.x, v.y, -v.z);
  mesh.uvs.insert(mesh.uvs.end(), prim.uvs.begin(), prim.uvs.end());
  return n;
}

void read_skin(const tinygltf::Model& m, const std::string& file, GltfRig& rig, Budget& budget) {
  for (std::size_t j = 0; j < rig.joints.size() && rig.skinned_node < 0; ++j) {
    const tinygltf::Node& n = m.nodes[rig.node_of_joint[j]];
    if (n.mesh >= 0 && n.skin >= 0) rig.skinned_node = int(rig.node_of_joint[j]);
  }
  if (rig.skinned_node < 0) return;
  const tinygltf::Node& node = m.nodes[std::size_t(rig.skinned_node)];
  const std::string where = "nodes[" + std::to_string(rig.skinned_node) + "]";
  if (std::size_t(node.skin) >= m.skins.size())
    fail(file, where + ".skin: skin " + std::to_string(node.skin) + " does not exist (the file has " +
                   std::to_string(m.skins.size()) + ")");
  if (std::size_t(node.mesh) >= m.meshes.size())
    fail(file, where + ".mesh: mesh " + std::to_string(node.mesh) + " does not exist (the file has " +
                   std::to_string(m.meshes.size()) + ")");
  rig.skin_index = node.skin;
  const tinygltf::Skin& s = m.skins[std::size_t(node.skin)];
  const std::string what = "skins[" + std::to_string(node.skin) + "]";
  if (s.joints.empty() || s.joints.size() > anim::kMaxJoints)
    fail(file, what + ".joints: has " + std::to_string(s.joints.size()) + " joints, expected 1 to " +
                   std::to_string(anim::kMaxJoints));
  for (std::size_t k = 0; k < s.joints.size(); ++k) {
    const int jn = s.joints[k];
    if (jn < 0 || std::size_t(jn) >= m.nodes.size() || rig.joint_of_node[std::size_t(jn)] < 0)
      fail(file,
           what + ".joints[" + std::to_string(k) + "]: node " + std::to_string(jn) +
               (jn >= 0 && std::size_t(jn) < m.nodes.size() ? " is not in the scene" : " does not exist") +
               " (expected a node of the scene's tree)");
    rig.skin_joints.push_back(std::uint32_t(rig.joint_of_node[std::size_t(jn)]));
  }
  rig.inverse_bind = inverse_binds(m, s, what, file, budget);
  const tinygltf::Mesh& mesh = m.meshes[std::size_t(node.mesh)];
  const auto label = [&](std::size_t p) {
    return "meshes[" + std::to_string(node.mesh) + "].primitives[" + std::to_string(p) + "]";
  };
  for (std::size_t p = 0; p < mesh.primitives.size(); ++p)
    reserve_primitive(m, mesh.primitives[p], label(p), file, budget);
  Dropped dropped;
  for (std::size_t p = 0; p < mesh.primitives.size(); ++p) {
    append_influences(m, mesh.primitives[p], label(p), file, rig, dropped);
    append_primitive(m, mesh.primitives[p], label(p), file, rig.mesh);
  }
  if (dropped.vertices > 0) rig.warnings.push_back(dropped_warning(file, dropped));
  // A primitive without normals or UVs leaves the lists short: computed for the whole mesh instead.
  if (rig.mesh.normals.size() != rig.mesh.positions.size()) rig.mesh.normals.clear();
  if (rig.mesh.uvs.size() != rig.mesh.positions.size()) rig.mesh.uvs.clear();
  finalize_mesh(file, rig.mesh);
}

}  // namespace gltf_rig

GltfRig read_gltf_rig(std::string_view bytes, const std::string& name, const std::filesystem::path& base_dir,
                      const AnimationSelection& selection, bool as_model) {
  const tinygltf::Model m = read_gltf_model(bytes, name, base_dir);
  const std::vector<gltf_anim::RawAnimation> anims = gltf_anim::read_animations(bytes, name);
  // The file's bytes and its external buffers; the parsed file already holds about twice that, so the
  // data read from it may take 4 times more for memory within 8 times the file, plus 1 MiB for the
  // per-joint and per-clip overheads that do not grow with the data.
  std::size_t file_bytes = bytes.size();
  for (const tinygltf::Buffer& b : m.buffers) file_bytes += b.data.size();
  gltf_rig::Budget budget(4 * file_bytes + (std::size_t(1) << 20), name);
  GltfRig rig;
  gltf_rig::read_tree(m, name, rig);
  gltf_rig::read_animation(m, anims, name, selection, rig, budget);
  gltf_rig::read_skin(m, name, rig, budget);
  if (as_model && is_node_tree(rig)) gltf_rig::read_tree_mesh(m, name, rig, budget);
  for (std::size_t a = 0; as_model && a < anims.size(); ++a) {
    GltfRig one;  // the tree again (no mesh), for read_animation
    one.joints = rig.joints;
    one.node_of_joint = rig.node_of_joint;
    one.joint_of_node = rig.joint_of_node;
    gltf_rig::read_animation(m, anims, name, {std::to_string(a), ""}, one, budget);
    rig.every.push_back(std::move(one.animation));
  }
  return rig;
}

GltfRig load_gltf_rig(const std::filesystem::path& path, const AnimationSelection& selection) {
  const std::string name = path.string();
  const std::string bytes = read_gltf_file(path, name);
  return read_gltf_rig(bytes, name, path.parent_path(), selection);
}

}  // namespace qs::assets
