#include "assets/load_mesh.h"

#include <algorithm>
#include <cctype>
#include <cstring>
#include <fstream>
#include <string>

#include "assets/gltf_loader.h"
#include "assets/obj_loader.h"
#include "assets/skull_txt.h"

namespace qs::assets {
namespace {

enum class Format { kObj, kGltf, kSkullTxt, kUnknown };

Format by_extension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  if (ext == ".obj") return Format::kObj;
  if (ext == ".gltf" || ext == ".glb") return Format::kGltf;
  if (ext == ".txt") return Format::kSkullTxt;
  return Format::kUnknown;
}

// Sniffs the first bytes: GLB magic, a JSON object, the skull.txt header, or OBJ statements.
Format by_content(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  char head[512] = {};
  in.read(head, sizeof head - 1);
  const std::string s(head, static_cast<std::size_t>(in.gcount()));
  if (s.size() >= 4 && std::memcmp(s.data(), "glTF", 4) == 0) return Format::kGltf;
  const std::size_t first = s.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return Format::kUnknown;
  if (s[first] == '{') return Format::kGltf;
  if (s.compare(first, 12, "VertexCount:") == 0) return Format::kSkullTxt;
  for (const char* word : {"v ", "vn ", "vt ", "f ", "o ", "g ", "mtllib ", "#"})
    if (s.compare(first, std::strlen(word), word) == 0) return Format::kObj;
  return Format::kUnknown;
}

}  // namespace

Mesh load_mesh(const std::filesystem::path& path) {
  const std::string name = path.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw LoadError(name + ": cannot open file (missing or not a file)");
  Format f = by_extension(path);
  if (f == Format::kUnknown) f = by_content(path);
  switch (f) {
    case Format::kObj:
      return load_obj(path);
    case Format::kGltf:
      return load_gltf(path);
    case Format::kSkullTxt:
      return load_skull_txt(path);
    case Format::kUnknown:
      break;
  }
  throw LoadError(name + ": unknown mesh format (expected .obj, .gltf, .glb or skull.txt)");
}

}  // namespace qs::assets
