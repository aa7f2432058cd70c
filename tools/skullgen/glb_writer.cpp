#include "glb_writer.h"

#include <initializer_list>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <glm/common.hpp>

#include "base/atomic_file.h"
#include "base/json_write.h"

namespace qs::skullgen {
namespace {

using base::json::Field;
using base::json::Layout;
using base::json::num;
using base::json::str;

std::string obj(std::initializer_list<Field> fields) {
  return base::json::object(fields, Layout::Compact);
}
std::string list(std::initializer_list<std::string> items) {
  return base::json::array(
      items, [](const std::string& s) { return s; }, Layout::Compact);
}
std::string vec(glm::vec3 v) {
  return base::json::numbers({v.x, v.y, v.z}, Layout::Compact);
}
std::string count(std::size_t n) {
  return num(std::uint64_t{n});
}

// The JSON chunk: one node, one mesh, three accessors (POSITION with its bounds, NORMAL, indices) over
// three views of the one buffer.
std::string gltf_json(const TriMesh& mesh, glm::vec3 lo, glm::vec3 hi, std::size_t bin_bytes) {
  const std::size_t nv = mesh.positions.size(), ni = mesh.indices.size();
  const std::size_t vbytes = nv * 12, ibytes = ni * 4;
  const auto view = [](std::size_t offset, std::size_t bytes, const char* target) {
    return obj(
        {{"buffer", "0"}, {"byteOffset", count(offset)}, {"byteLength", count(bytes)}, {"target", target}});
  };
  const auto accessor = [](const char* view, const char* component, std::size_t n, const char* type) {
    return std::vector<Field>{
        {"bufferView", view}, {"componentType", component}, {"count", count(n)}, {"type", str(type)}};
  };
  std::vector<Field> position = accessor("0", "5126", nv, "VEC3");
  position.emplace_back("min", vec(lo));
  position.emplace_back("max", vec(hi));
  const std::string primitive =
      obj({{"attributes", obj({{"POSITION", "0"}, {"NORMAL", "1"}})}, {"indices", "2"}, {"mode", "4"}});
  return obj({
      {"asset", obj({{"version", str("2.0")}, {"generator", str("quatskull skullgen")}})},
      {"scene", "0"},
      {"scenes", list({obj({{"nodes", "[0]"}})})},
      {"nodes", list({obj({{"mesh", "0"}, {"name", str("skull")}})})},
      {"meshes", list({obj({{"name", str("skull")}, {"primitives", list({primitive})}})})},
      {"accessors", list({base::json::object(position, Layout::Compact),
                          base::json::object(accessor("1", "5126", nv, "VEC3"), Layout::Compact),
                          base::json::object(accessor("2", "5125", ni, "SCALAR"), Layout::Compact)})},
      {"bufferViews",
       list({view(0, vbytes, "34962"), view(vbytes, vbytes, "34962"), view(2 * vbytes, ibytes, "34963")})},
      {"buffers", list({obj({{"byteLength", count(bin_bytes)}})})},
  });
}

void put_u32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}
template <typename T>
void put_raw(std::vector<std::uint8_t>& out, const std::vector<T>& data) {
  const auto* bytes = reinterpret_cast<const std::uint8_t*>(data.data());
  out.insert(out.end(), bytes, bytes + data.size() * sizeof(T));
}

}  // namespace

std::vector<std::uint8_t> encode_glb(const TriMesh& mesh) {
  if (mesh.positions.empty() || mesh.normals.size() != mesh.positions.size() || mesh.indices.empty())
    throw std::invalid_argument("encode_glb: mesh needs positions, matching normals and indices");
  glm::vec3 lo = mesh.positions[0], hi = mesh.positions[0];
  for (const glm::vec3& p : mesh.positions) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  // BIN chunk: positions, normals, indices (all 4-byte aligned already).
  std::vector<std::uint8_t> bin;
  put_raw(bin, mesh.positions);
  put_raw(bin, mesh.normals);
  put_raw(bin, mesh.indices);

  std::string json = gltf_json(mesh, lo, hi, bin.size());
  while (json.size() % 4) json += ' ';  // the JSON chunk is padded with spaces

  std::vector<std::uint8_t> out;
  const std::size_t total = 12 + 8 + json.size() + 8 + bin.size();
  put_u32(out, 0x46546C67u);  // "glTF"
  put_u32(out, 2);
  put_u32(out, static_cast<std::uint32_t>(total));
  put_u32(out, static_cast<std::uint32_t>(json.size()));
  put_u32(out, 0x4E4F534Au);  // "JSON"
  out.insert(out.end(), json.begin(), json.end());
  put_u32(out, static_cast<std::uint32_t>(bin.size()));
  put_u32(out, 0x004E4942u);  // "BIN\0"
  out.insert(out.end(), bin.begin(), bin.end());
  return out;
}

void write_glb(const std::filesystem::path& path, const TriMesh& mesh) {
  const std::vector<std::uint8_t> bytes = encode_glb(mesh);
  base::write_file_atomically(
      path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()), base::Sync::Durable);
}

}  // namespace qs::skullgen
