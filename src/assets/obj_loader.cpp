#include "assets/obj_loader.h"

#include <tiny_obj_loader.h>

#include <algorithm>
#include <sstream>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "assets/mesh_utils.h"
#include "assets/model_file.h"

namespace qs::assets {
namespace {

struct CornerHash {
  std::size_t operator()(const tinyobj::index_t& i) const {
    std::uint64_t h = static_cast<std::uint32_t>(i.vertex_index) * 0x9E3779B97F4A7C15ull;
    h ^= (h >> 29) + static_cast<std::uint32_t>(i.normal_index) * 0xBF58476D1CE4E5B9ull;
    h ^= (h >> 31) + static_cast<std::uint32_t>(i.texcoord_index) * 0x94D049BB133111EBull;
    return static_cast<std::size_t>(h ^ (h >> 32));
  }
};
struct CornerEq {
  bool operator()(const tinyobj::index_t& a, const tinyobj::index_t& b) const {
    return a.vertex_index == b.vertex_index && a.normal_index == b.normal_index &&
           a.texcoord_index == b.texcoord_index;
  }
};

std::string trim(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r' || s.back() == ' ')) s.pop_back();
  return s;
}

// The lines the mesh is made of (v, vn, vt, f, o, g); every other line is blanked, byte for byte, so
// tinyobjloader's line numbers stay right. Dropped: mtllib (it would open any path the file names:
// /dev/zero grows memory without bound, a FIFO hangs), usemtl, and statements whose parsing is unsafe
// or costly in tinyobjloader 2.0: vw (a float-to-int overflow on 1e308), t (8192-entry tags per line).
std::string geometry_lines(std::string_view text) {
  std::string out(text);
  std::size_t start = 0;
  while (start < out.size()) {
    std::size_t end = out.find_first_of("\r\n", start);
    if (end == std::string::npos) end = out.size();
    std::size_t i = start;
    while (i < end && (out[i] == ' ' || out[i] == '\t')) ++i;
    std::size_t j = i;
    while (j < end && out[j] != ' ' && out[j] != '\t') ++j;
    const std::string_view word(out.data() + i, j - i);
    const bool keep =
        word == "v" || word == "vn" || word == "vt" || word == "f" || word == "o" || word == "g";
    if (!keep) std::fill(out.begin() + std::ptrdiff_t(start), out.begin() + std::ptrdiff_t(end), ' ');
    start = end + 1;
  }
  return out;
}

// Merges every shape's triangles; corners with the same index triple become one vertex.
Mesh build_mesh(const std::string& name, const tinyobj::attrib_t& attrib,
                const std::vector<tinyobj::shape_t>& shapes) {
  const std::size_t nv = attrib.vertices.size() / 3, nn = attrib.normals.size() / 3,
                    nt = attrib.texcoords.size() / 2;

  Mesh mesh;
  bool all_normals = true, all_uvs = true;
  std::unordered_map<tinyobj::index_t, std::uint32_t, CornerHash, CornerEq> seen;
  for (const tinyobj::shape_t& shape : shapes) {
    std::size_t offset = 0;
    for (std::size_t f = 0; f < shape.mesh.num_face_vertices.size(); ++f) {
      const std::size_t corners = shape.mesh.num_face_vertices[f];
      if (corners != 3 || offset + 3 > shape.mesh.indices.size())
        throw LoadError(name + ": shape '" + shape.name + "' face " + std::to_string(f) +
                        " could not be triangulated");
      for (std::size_t k = 0; k < 3; ++k) {
        const tinyobj::index_t c = shape.mesh.indices[offset + k];
        if (c.vertex_index < 0 || std::size_t(c.vertex_index) >= nv)
          throw LoadError(name + ": shape '" + shape.name + "' face " + std::to_string(f) +
                          " uses a vertex that does not exist (the file has " + std::to_string(nv) + ")");
        if (c.normal_index >= 0 && std::size_t(c.normal_index) >= nn)
          throw LoadError(name + ": shape '" + shape.name + "' face " + std::to_string(f) +
                          " uses a normal that does not exist");
        if (c.texcoord_index >= 0 && std::size_t(c.texcoord_index) >= nt)
          throw LoadError(name + ": shape '" + shape.name + "' face " + std::to_string(f) +
                          " uses a texture coordinate that does not exist");
        all_normals = all_normals && c.normal_index >= 0;
        all_uvs = all_uvs && c.texcoord_index >= 0;
        const auto [it, fresh] = seen.try_emplace(c, static_cast<std::uint32_t>(mesh.positions.size()));
        if (fresh) {
          const std::size_t v = std::size_t(c.vertex_index) * 3;
          mesh.positions.emplace_back(attrib.vertices[v], attrib.vertices[v + 1], attrib.vertices[v + 2]);
          if (c.normal_index >= 0) {
            const std::size_t n = std::size_t(c.normal_index) * 3;
            mesh.normals.emplace_back(attrib.normals[n], attrib.normals[n + 1], attrib.normals[n + 2]);
          } else {
            mesh.normals.emplace_back(0.0f);
          }
          if (c.texcoord_index >= 0) {
            const std::size_t t = std::size_t(c.texcoord_index) * 2;
            mesh.uvs.emplace_back(attrib.texcoords[t], 1.0f - attrib.texcoords[t + 1]);
          } else {
            mesh.uvs.emplace_back(0.0f);
          }
        }
        mesh.indices.push_back(it->second);
      }
      offset += 3;
    }
  }
  // A partial attribute is as good as none: finalize_mesh recomputes the whole set.
  if (!all_normals) mesh.normals.clear();
  if (!all_uvs) mesh.uvs.clear();
  finalize_mesh(name, mesh);
  return mesh;
}

}  // namespace

Mesh parse_obj(std::string_view text, const std::string& name) {
  std::string kept = geometry_lines(text);
  std::istringstream in(std::move(kept));
  tinyobj::attrib_t attrib;
  std::vector<tinyobj::shape_t> shapes;
  std::vector<tinyobj::material_t> materials;
  std::string warn, err;
  // No MaterialReader: mtllib lines are gone anyway, and tinyobjloader then never opens a file.
  if (!tinyobj::LoadObj(&attrib, &shapes, &materials, &warn, &err, &in, nullptr, /*triangulate=*/true,
                        /*default_vcols_fallback=*/false)) {
    err = trim(err);
    throw LoadError(name + ": " + (err.empty() ? std::string("not a readable OBJ file") : err));
  }
  return build_mesh(name, attrib, shapes);
}

Mesh load_obj(const std::filesystem::path& path) {
  const std::string name = path.string();
  return parse_obj(read_model_file(path, name), name);
}

}  // namespace qs::assets
