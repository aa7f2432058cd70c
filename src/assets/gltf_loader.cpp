#include "assets/gltf_loader.h"

#include <tiny_gltf.h>

#include <algorithm>
#include <cctype>
#include <cstring>
#include <optional>
#include <stdexcept>

#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>

#include "assets/gltf_model.h"
#include "assets/gltf_scan.h"
#include "assets/mesh_utils.h"
#include "assets/model_file.h"
#include "base/read_file.h"

namespace qs::assets {
namespace {

// We only need geometry: accept every image without decoding it.
bool ignore_image(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*,
                  int, void*) {
  return true;
}

std::string trim(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r' || s.back() == ' ')) s.pop_back();
  return s;
}

// One accessor's bytes, checked to lie inside its buffer: element i is at data + i * stride.
struct View {
  const unsigned char* data = nullptr;
  std::size_t count = 0, stride = 0;
  int component = 0;
};

class Reader {
 public:
  Reader(const tinygltf::Model& model, const std::string& name) : m_(model), name_(name) {}

  [[noreturn]] void fail(const std::string& what) const { throw LoadError(name_ + ": " + what); }

  // what: e.g. "mesh 0 primitive 1 POSITION"; components: 1 (SCALAR), 2 (VEC2) or 3 (VEC3).
  View view(int index, const std::string& what, int components) const {
    if (index < 0 || std::size_t(index) >= m_.accessors.size()) fail(what + ": accessor index out of range");
    const tinygltf::Accessor& a = m_.accessors[index];
    if (a.sparse.isSparse) fail(what + ": sparse accessors are not supported");
    if (a.bufferView < 0 || std::size_t(a.bufferView) >= m_.bufferViews.size())
      fail(what + ": accessor has no valid bufferView");
    const int ncomp = tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(a.type));
    if (ncomp != components)
      fail(what + ": accessor has " + std::to_string(ncomp) + " components, expected " +
           std::to_string(components));
    const std::size_t csize = component_size(a.componentType);
    if (csize == 0) fail(what + ": unknown componentType " + std::to_string(a.componentType));
    const std::size_t elem = csize * std::size_t(ncomp);
    const tinygltf::BufferView& bv = m_.bufferViews[a.bufferView];
    if (bv.buffer < 0 || std::size_t(bv.buffer) >= m_.buffers.size())
      fail(what + ": bufferView has no valid buffer");
    const std::vector<unsigned char>& buf = m_.buffers[bv.buffer].data;
    if (bv.byteOffset > buf.size() || bv.byteLength > buf.size() - bv.byteOffset)
      fail(what + ": bufferView reaches past the end of its buffer (is the .bin missing or short?)");
    const std::size_t stride = bv.byteStride ? bv.byteStride : elem;
    if (stride < elem) fail(what + ": byteStride is smaller than one element");
    View v;
    v.count = a.count;
    v.stride = stride;
    v.component = a.componentType;
    if (a.count > 0) {
      // Last element must end inside the view; written to avoid overflow.
      if (a.byteOffset > bv.byteLength || elem > bv.byteLength - a.byteOffset ||
          (a.count - 1) > (bv.byteLength - a.byteOffset - elem) / stride)
        fail(what + ": accessor reaches past the end of its bufferView");
    }
    v.data = buf.data() + bv.byteOffset + a.byteOffset;
    return v;
  }

  template <int N>
  std::vector<glm::vec<N, float>> floats(int index, const std::string& what, bool allow_normalized) const {
    const View v = view(index, what, N);
    const tinygltf::Accessor& a = m_.accessors[index];
    const bool ok = v.component == TINYGLTF_COMPONENT_TYPE_FLOAT ||
                    (allow_normalized && a.normalized &&
                     (v.component == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
                      v.component == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT));
    if (!ok)
      fail(what + ": componentType " + std::to_string(v.component) + " is not supported here" +
           (allow_normalized ? " (float or normalized u8/u16 expected)" : " (float expected)"));
    std::vector<glm::vec<N, float>> out(v.count);
    for (std::size_t i = 0; i < v.count; ++i) {
      const unsigned char* p = v.data + i * v.stride;
      for (int c = 0; c < N; ++c) {
        if (v.component == TINYGLTF_COMPONENT_TYPE_FLOAT) {
          std::memcpy(&out[i][c], p + std::ptrdiff_t{4} * c, 4);
        } else if (v.component == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE) {
          out[i][c] = float(p[c]) / 255.0f;
        } else {
          std::uint16_t s;
          std::memcpy(&s, p + std::ptrdiff_t{2} * c, 2);
          out[i][c] = float(s) / 65535.0f;
        }
      }
    }
    return out;
  }

  std::vector<std::uint32_t> indices(int index, const std::string& what) const {
    const View v = view(index, what, 1);
    std::vector<std::uint32_t> out(v.count);
    for (std::size_t i = 0; i < v.count; ++i) {
      const unsigned char* p = v.data + i * v.stride;
      switch (v.component) {
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
          out[i] = p[0];
          break;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
          std::uint16_t s;
          std::memcpy(&s, p, 2);
          out[i] = s;
          break;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
          std::memcpy(&out[i], p, 4);
          break;
        default:
          fail(what + ": indices must be unsigned byte, short or int");
      }
    }
    return out;
  }

 private:
  const tinygltf::Model& m_;
  const std::string& name_;
};

const char* mode_name(int mode) {
  switch (mode) {
    case TINYGLTF_MODE_POINTS:
      return "POINTS";
    case TINYGLTF_MODE_LINE:
      return "LINES";
    case TINYGLTF_MODE_LINE_LOOP:
      return "LINE_LOOP";
    case TINYGLTF_MODE_LINE_STRIP:
      return "LINE_STRIP";
    case TINYGLTF_MODE_TRIANGLE_STRIP:
      return "TRIANGLE_STRIP";
    case TINYGLTF_MODE_TRIANGLE_FAN:
      return "TRIANGLE_FAN";
    default:
      return "unknown";
  }
}

glm::mat4 local_matrix(const tinygltf::Node& n, const Reader& r, int index) {
  if (!n.matrix.empty()) {
    if (n.matrix.size() != 16) r.fail("node " + std::to_string(index) + ": matrix must have 16 numbers");
    glm::dmat4 m = glm::make_mat4(n.matrix.data());  // glTF and GLM are both column-major
    return glm::mat4(m);
  }
  glm::dmat4 t(1.0), rot(1.0), s(1.0);
  if (!n.translation.empty()) {
    if (n.translation.size() != 3)
      r.fail("node " + std::to_string(index) + ": translation must have 3 numbers");
    t[3] = glm::dvec4(n.translation[0], n.translation[1], n.translation[2], 1.0);
  }
  if (!n.rotation.empty()) {
    if (n.rotation.size() != 4) r.fail("node " + std::to_string(index) + ": rotation must have 4 numbers");
    // glTF stores x, y, z, w; glm::dquat's constructor takes w first.
    rot = glm::mat4_cast(
        glm::normalize(glm::dquat(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2])));
  }
  if (!n.scale.empty()) {
    if (n.scale.size() != 3) r.fail("node " + std::to_string(index) + ": scale must have 3 numbers");
    s = glm::scale(glm::dmat4(1.0), glm::dvec3(n.scale[0], n.scale[1], n.scale[2]));
  }
  return glm::mat4(t * rot * s);
}

class Builder {
 public:
  Builder(const tinygltf::Model& m, const std::string& name)
      : m_(m), r_(m, name), visited_(m.nodes.size(), 0) {}

  void node(int index, const glm::mat4& parent, int depth) {
    if (index < 0 || std::size_t(index) >= m_.nodes.size())
      r_.fail("node index " + std::to_string(index) + " out of range");
    // glTF nodes form disjoint trees; a second visit means a cycle or a shared child.
    if (visited_[index]++) r_.fail("node " + std::to_string(index) + " appears twice in the scene (cycle?)");
    if (depth > 1000) r_.fail("node hierarchy is deeper than 1000 levels");
    const tinygltf::Node& n = m_.nodes[index];
    const glm::mat4 world = parent * local_matrix(n, r_, index);
    if (n.mesh >= 0) {
      if (std::size_t(n.mesh) >= m_.meshes.size())
        r_.fail("node " + std::to_string(index) + ": mesh index out of range");
      mesh(n.mesh, world);
    }
    for (int c : n.children) node(c, world, depth + 1);
  }

  bool all_uvs() const { return all_uvs_; }
  Mesh take() { return std::move(out_); }

 private:
  void mesh(int mi, const glm::mat4& world) {
    const glm::mat3 linear(world);
    const float det = glm::determinant(linear);
    if (det == 0.0f) return;  // collapsed to a plane or point by a zero scale: nothing to draw
    const glm::mat3 normal_matrix = glm::inverseTranspose(linear);
    const tinygltf::Mesh& gm = m_.meshes[mi];
    for (std::size_t pi = 0; pi < gm.primitives.size(); ++pi) {
      const tinygltf::Primitive& p = gm.primitives[pi];
      const std::string what = "mesh " + std::to_string(mi) + " primitive " + std::to_string(pi);
      if (p.mode != TINYGLTF_MODE_TRIANGLES)
        r_.fail(what + ": mode " + std::to_string(p.mode) + " (" + mode_name(p.mode) +
                ") is not supported, only TRIANGLES (4)");
      const auto pos_it = p.attributes.find("POSITION");
      if (pos_it == p.attributes.end()) r_.fail(what + ": has no POSITION attribute");
      Mesh prim;
      prim.positions = r_.floats<3>(pos_it->second, what + " POSITION", false);
      const std::size_t n = prim.positions.size();
      if (const auto it = p.attributes.find("NORMAL"); it != p.attributes.end()) {
        prim.normals = r_.floats<3>(it->second, what + " NORMAL", false);
        if (prim.normals.size() != n) r_.fail(what + ": NORMAL count differs from POSITION count");
      }
      if (const auto it = p.attributes.find("TEXCOORD_0"); it != p.attributes.end()) {
        prim.uvs = r_.floats<2>(it->second, what + " TEXCOORD_0", true);
        if (prim.uvs.size() != n) r_.fail(what + ": TEXCOORD_0 count differs from POSITION count");
      } else {
        all_uvs_ = false;
      }
      if (p.indices >= 0) {
        prim.indices = r_.indices(p.indices, what + " indices");
      } else {
        prim.indices.resize(n);
        for (std::size_t i = 0; i < n; ++i) prim.indices[i] = static_cast<std::uint32_t>(i);
      }
      if (prim.indices.size() % 3 != 0) r_.fail(what + ": index count is not a multiple of 3");
      for (std::uint32_t i : prim.indices)
        if (i >= n)
          r_.fail(what + ": index " + std::to_string(i) + " is out of range (" + std::to_string(n) +
                  " vertices)");
      for (glm::vec3& v : prim.positions) v = glm::vec3(world * glm::vec4(v, 1.0f));
      for (glm::vec3& v : prim.normals) v = normal_matrix * v;
      if (det < 0.0f)  // a mirroring transform turns counter-clockwise into clockwise
        for (std::size_t t = 0; t < prim.indices.size(); t += 3)
          std::swap(prim.indices[t + 1], prim.indices[t + 2]);
      if (prim.normals.empty()) compute_normals(prim);
      append(prim, what);
    }
  }

  void append(const Mesh& prim, const std::string& what) {
    const std::size_t base = out_.positions.size();
    if (base + prim.positions.size() > 0xFFFFFFFFull)
      r_.fail(what + ": more vertices than 32-bit indices can address");
    out_.positions.insert(out_.positions.end(), prim.positions.begin(), prim.positions.end());
    out_.normals.insert(out_.normals.end(), prim.normals.begin(), prim.normals.end());
    if (prim.uvs.empty())
      out_.uvs.resize(out_.positions.size(), glm::vec2(0.0f));
    else
      out_.uvs.insert(out_.uvs.end(), prim.uvs.begin(), prim.uvs.end());
    for (std::uint32_t i : prim.indices) out_.indices.push_back(static_cast<std::uint32_t>(base + i));
  }

  const tinygltf::Model& m_;
  Reader r_;
  std::vector<int> visited_;
  Mesh out_;
  bool all_uvs_ = true;
};

// What tinygltf may read besides the model file: regular files inside the allowed folders, each at
// most kMaxModelFileBytes. data: URIs never get here (tinygltf decodes them itself).
struct ExternalFiles {
  std::vector<std::filesystem::path> roots;  // canonical
};

bool inside(const std::filesystem::path& file, const std::filesystem::path& root) {
  const auto [r, f] = std::mismatch(root.begin(), root.end(), file.begin(), file.end());
  return r == root.end();
}

// Said yes for any name, so that read_external gets to say why a file is refused (tinygltf would
// report every refusal as "File not found").
bool any_file_exists(const std::string&, void*) {
  return true;
}
std::string same_path(const std::string& path, void*) {
  return path;  // tinygltf's default expands ~ and $VARS; a model's URI should mean what it says
}
bool no_writing(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
  *err = "loading never writes files";
  return false;
}

bool read_external(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* user) {
  const auto& files = *static_cast<const ExternalFiles*>(user);
  std::error_code ec;
  const std::filesystem::path real = std::filesystem::weakly_canonical(path, ec);
  bool allowed = false;
  for (const auto& root : files.roots) allowed = allowed || (!ec && inside(real, root));
  if (!allowed) {
    *err = "refused: outside the model's folder";
    return false;
  }
  std::string error;
  const std::optional<std::string> bytes = base::read_regular_file(real, kMaxModelFileBytes, error);
  if (!bytes) {
    *err = error;
    return false;
  }
  out->assign(bytes->begin(), bytes->end());
  return true;
}

// Required extensions that change how geometry is stored; without them the accessors are empty.
const char* unsupported_geometry_extension(const std::vector<std::string>& required) {
  for (const std::string& e : required) {
    if (e == "KHR_draco_mesh_compression") return "KHR_draco_mesh_compression (Draco mesh compression)";
    if (e == "EXT_meshopt_compression") return "EXT_meshopt_compression (meshoptimizer compression)";
  }
  return nullptr;
}

// Refuses what tinygltf must not see: JSON nested too deep, glTF 1.0 (its own wording is about
// fields 1.0 did not have).
void check_json(std::string_view json, const std::string& name) {
  const JsonOutline o = scan_json_outline(json);
  if (o.too_deep_at)
    throw LoadError(name + ": JSON nested deeper than " + std::to_string(base::kMaxJsonDepth) +
                    " levels (line " + std::to_string(o.too_deep_at->first) + ", column " +
                    std::to_string(o.too_deep_at->second) + ")");
  if (!o.asset_version.empty() && o.asset_version.rfind("2.", 0) != 0)
    throw LoadError(name + ": glTF version " + o.asset_version.substr(0, 20) +
                    " is not supported; only glTF 2.0 is (convert 1.0 files, e.g. with gltf-pipeline)");
}

}  // namespace

tinygltf::Model read_gltf_model(std::string_view bytes, const std::string& name,
                                const std::filesystem::path& base_dir,
                                std::span<const std::filesystem::path> extra_roots) {
  const bool binary = bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0;
  std::string error;
  if (binary) {
    const std::optional<std::string_view> json = glb_json_chunk(bytes, error);
    if (!json) throw LoadError(name + ": " + error);
    check_json(*json, name);
  } else {
    check_json(bytes, name);
  }

  ExternalFiles files;
  std::error_code ec;
  files.roots.push_back(std::filesystem::weakly_canonical(base_dir.empty() ? "." : base_dir, ec));
  for (const auto& r : extra_roots) files.roots.push_back(std::filesystem::weakly_canonical(r, ec));
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(&ignore_image, nullptr);
  loader.SetFsCallbacks(
      tinygltf::FsCallbacks{&any_file_exists, &same_path, &read_external, &no_writing, &files});
  tinygltf::Model model;
  std::string err, warn;
  const std::string dir = base_dir.empty() ? std::string(".") : base_dir.string();
  const auto size = static_cast<unsigned int>(bytes.size());
  bool ok = false;
  try {
    ok = binary ? loader.LoadBinaryFromMemory(&model, &err, &warn,
                                              reinterpret_cast<const unsigned char*>(bytes.data()), size, dir)
                : loader.LoadASCIIFromString(&model, &err, &warn, bytes.data(), size, dir);
  } catch (const std::exception& e) {
    // tinygltf 2.7 indexes with .at() in places, e.g. a GLB whose buffer 0 says "byteLength": 0 throws
    // std::out_of_range: still bad input, named with the file.
    throw LoadError(name + ": not a readable glTF file (tinygltf: " + e.what() + ")");
  }
  if (!ok) {
    err = trim(err);
    throw LoadError(name + ": " + (err.empty() ? std::string("not a readable glTF file") : err));
  }
  return model;
}

std::string read_gltf_file(const std::filesystem::path& path, const std::string& name) {
  std::string bytes = read_model_file(path, name);
  std::string ext = path.extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext == ".glb" && (bytes.size() < 4 || std::memcmp(bytes.data(), "glTF", 4) != 0))
    throw LoadError(name + ": not a GLB file (wrong magic, expected 'glTF')");
  return bytes;
}

Mesh parse_gltf(std::string_view bytes, const std::string& name, const std::filesystem::path& base_dir,
                std::span<const std::filesystem::path> extra_roots) {
  const tinygltf::Model model = read_gltf_model(bytes, name, base_dir, extra_roots);
  if (const char* ext = unsupported_geometry_extension(model.extensionsRequired))
    throw LoadError(name + ": requires " + ext + ", which is not supported");
  if (model.scenes.empty()) throw LoadError(name + ": glTF file has no scene");
  if (model.defaultScene >= 0 && std::size_t(model.defaultScene) >= model.scenes.size())
    throw LoadError(name + ": default scene " + std::to_string(model.defaultScene) + " does not exist");
  const std::size_t scene = model.defaultScene >= 0 ? std::size_t(model.defaultScene) : 0;
  Builder b(model, name);
  for (int root : model.scenes[scene].nodes) b.node(root, glm::mat4(1.0f), 0);
  const bool all_uvs = b.all_uvs();
  Mesh mesh = b.take();
  if (!all_uvs) mesh.uvs.clear();
  finalize_mesh(name, mesh);
  return mesh;
}

Mesh load_gltf(const std::filesystem::path& path, std::span<const std::filesystem::path> extra_roots) {
  const std::string name = path.string();
  const std::string bytes = read_gltf_file(path, name);
  return parse_gltf(bytes, name, path.parent_path(), extra_roots);
}

}  // namespace qs::assets
