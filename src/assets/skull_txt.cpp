#include "assets/skull_txt.h"

#include "assets/mesh_utils.h"
#include "assets/model_file.h"
#include "assets/text_tokens.h"
#include "base/atomic_file.h"
#include "base/format_number.h"

namespace qs::assets {
namespace {

// The smallest text a vertex line can be ("0 0 0 0 0 0\n") and a triangle line ("0 0 0\n"): a header
// that claims more entries than the rest of the file could hold is a lie, caught before allocating.
constexpr std::size_t kMinVertexBytes = 12;
constexpr std::size_t kMinTriangleBytes = 6;

}  // namespace

Mesh parse_skull_txt(std::string_view text, const std::string& name) {
  TextTokens tok(text, name);
  tok.expect("VertexCount:", "at the start of the file");
  const std::uint64_t nv = tok.count("VertexCount");
  tok.expect("TriangleCount:", "after the vertex count");
  const std::uint64_t nt = tok.count("TriangleCount");
  if (nv > tok.remaining() / kMinVertexBytes)
    tok.fail("VertexCount " + std::to_string(nv) + " is more than the rest of the file can hold");
  if (nt > tok.remaining() / kMinTriangleBytes)
    tok.fail("TriangleCount " + std::to_string(nt) + " is more than the rest of the file can hold");
  if (nv * kMinVertexBytes + nt * kMinTriangleBytes > tok.remaining())
    tok.fail("VertexCount and TriangleCount together are more than the rest of the file can hold");
  tok.expect("VertexList", "after the header");
  // The "(pos, normal)" description is free text up to the opening brace.
  for (std::string_view t = tok.next(); t != "{"; t = tok.next())
    if (t.empty() || t == "}") tok.fail("expected '{' to open the VertexList");

  Mesh mesh;
  mesh.positions.reserve(nv);
  mesh.normals.reserve(nv);
  for (std::uint64_t i = 0; i < nv; ++i) {
    glm::vec3 p, n;
    p.x = tok.any_number("a position");
    p.y = tok.any_number("a position");
    p.z = tok.any_number("a position");
    n.x = tok.any_number("a normal");
    n.y = tok.any_number("a normal");
    n.z = tok.any_number("a normal");
    mesh.positions.push_back(p);
    mesh.normals.push_back(n);
  }
  tok.expect("}", "after VertexCount vertices (more vertices than the header says?)");
  tok.expect("TriangleList", "after the VertexList");
  tok.expect("{", "to open the TriangleList");
  mesh.indices.reserve(nt * 3);
  for (std::uint64_t t = 0; t < nt; ++t) {
    std::uint32_t idx[3];
    for (std::uint32_t& v : idx) {
      const std::uint64_t k = tok.count("a vertex index");
      if (k >= nv)
        tok.fail("triangle " + std::to_string(t) + " uses vertex " + std::to_string(k) +
                 " but VertexCount is " + std::to_string(nv));
      v = static_cast<std::uint32_t>(k);
    }
    // Kept in file order: see skull_txt.h for why D3D's clockwise front needs no swap here.
    mesh.indices.insert(mesh.indices.end(), {idx[0], idx[1], idx[2]});
  }
  tok.expect("}", "after TriangleCount triangles (more triangles than the header says?)");
  const std::string_view rest = tok.next();
  if (!rest.empty()) tok.fail("unexpected " + TextTokens::describe(rest) + " after the TriangleList");
  finalize_mesh(name, mesh);
  return mesh;
}

Mesh load_skull_txt(const std::filesystem::path& path) {
  const std::string name = path.string();
  return parse_skull_txt(read_model_file(path, name), name);
}

void write_skull_txt(const std::filesystem::path& path, const Mesh& mesh) {
  if (mesh.normals.size() != mesh.positions.size() || mesh.indices.size() % 3 != 0)
    throw std::runtime_error(path.string() + ": mesh has mismatched normals or a partial triangle");
  std::string out;
  out.reserve(mesh.positions.size() * 64 + mesh.indices.size() * 8 + 128);
  out += "VertexCount: " + std::to_string(mesh.positions.size());
  out += "\nTriangleCount: " + std::to_string(mesh.indices.size() / 3);
  out += "\nVertexList (pos, normal)\n{\n";
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    const glm::vec3 p = mesh.positions[i], n = mesh.normals[i];
    for (const float v : {p.x, p.y, p.z, n.x, n.y, n.z}) {
      out += ' ';
      out += base::shortest(v);  // the shortest text that reads back to exactly v: lossless
    }
    out += '\n';
  }
  out += "}\nTriangleList\n{\n";
  for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
    for (const std::uint32_t v : {mesh.indices[t], mesh.indices[t + 1], mesh.indices[t + 2]}) {
      out += ' ';
      out += std::to_string(v);
    }
    out += '\n';
  }
  out += "}\n";

  base::write_file_atomically(path, out, base::Sync::Durable);
}

}  // namespace qs::assets
