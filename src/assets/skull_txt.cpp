#include "assets/skull_txt.h"

#include <charconv>
#include <system_error>

#include "assets/mesh_utils.h"
#include "assets/model_file.h"
#include "base/atomic_file.h"
#include "base/format_number.h"

namespace qs::assets {
namespace {

// The smallest text a vertex line can be ("0 0 0 0 0 0\n") and a triangle line ("0 0 0\n"): a header
// that claims more entries than the rest of the file could hold is a lie, caught before allocating.
constexpr std::size_t kMinVertexBytes = 12;
constexpr std::size_t kMinTriangleBytes = 6;

// Whitespace-separated tokens with line numbers for the error messages.
class Tokens {
 public:
  Tokens(std::string_view text, const std::string& name) : text_(text), name_(name) {}

  // Next token; empty at the end of the file.
  std::string_view next() {
    while (pos_ < text_.size() && is_space(text_[pos_])) {
      if (text_[pos_] == '\n') ++line_;
      ++pos_;
    }
    const std::size_t start = pos_;
    while (pos_ < text_.size() && !is_space(text_[pos_])) ++pos_;
    return text_.substr(start, pos_ - start);
  }
  std::size_t remaining() const { return text_.size() - pos_; }

  [[noreturn]] void fail(const std::string& what) const {
    throw LoadError(name_ + ": line " + std::to_string(line_) + ": " + what);
  }
  void expect(std::string_view word, const char* context) {
    const std::string_view t = next();
    if (t != word)
      fail(std::string("expected '") + std::string(word) + "' " + context + ", found " + describe(t));
  }
  static std::string describe(std::string_view t) {
    return t.empty() ? std::string("end of file") : "'" + std::string(t.substr(0, 40)) + "'";
  }

  float number(const char* what) {
    std::string_view t = next();
    if (t.size() > 1 && t[0] == '+') t.remove_prefix(1);  // from_chars does not take a leading '+'.
    float v = 0.0f;
    // from_chars ignores the locale and reads "2.0857e-005", "nan" and "inf" (rejected later).
    const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (t.empty() || ec != std::errc() || end != t.data() + t.size())
      fail(std::string("expected a number for ") + what + ", found " + describe(t));
    return v;
  }
  std::uint64_t count(const char* what) {
    const std::string_view t = next();
    std::uint64_t v = 0;
    const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (t.empty() || ec != std::errc() || end != t.data() + t.size())
      fail(std::string("expected a non-negative integer for ") + what + ", found " + describe(t));
    return v;
  }

 private:
  static bool is_space(char c) {
    return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v';
  }
  std::string_view text_;
  const std::string& name_;
  std::size_t pos_ = 0;
  std::size_t line_ = 1;
};

}  // namespace

Mesh parse_skull_txt(std::string_view text, const std::string& name) {
  Tokens tok(text, name);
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
    p.x = tok.number("a position");
    p.y = tok.number("a position");
    p.z = tok.number("a position");
    n.x = tok.number("a normal");
    n.y = tok.number("a normal");
    n.z = tok.number("a normal");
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
  if (!rest.empty()) tok.fail("unexpected " + Tokens::describe(rest) + " after the TriangleList");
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
