#include "glb_writer.h"

#include <charconv>
#include <stdexcept>
#include <string>
#include <string_view>

#include <glm/common.hpp>

#include "base/atomic_file.h"

namespace qs::skullgen {
namespace {

// %.9g round-trips every float exactly; to_chars gives exactly printf's %.9g text in the "C" locale,
// whatever LC_NUMERIC says (snprintf would follow it, e.g. "0,5").
std::string num(float f) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, static_cast<double>(f), std::chars_format::general, 9);
  return std::string(buf, r.ptr);
}
std::string vec(glm::vec3 v) {
  return "[" + num(v.x) + "," + num(v.y) + "," + num(v.z) + "]";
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
  const std::size_t nv = mesh.positions.size(), ni = mesh.indices.size();
  const std::size_t vbytes = nv * 12, ibytes = ni * 4;

  // BIN chunk: positions, normals, indices (all 4-byte aligned already).
  std::vector<std::uint8_t> bin;
  put_raw(bin, mesh.positions);
  put_raw(bin, mesh.normals);
  put_raw(bin, mesh.indices);

  const std::string sv = std::to_string(vbytes);
  std::string json =
      "{\"asset\":{\"version\":\"2.0\",\"generator\":\"quatskull skullgen\"},"
      "\"scene\":0,\"scenes\":[{\"nodes\":[0]}],\"nodes\":[{\"mesh\":0,\"name\":\"skull\"}],"
      "\"meshes\":[{\"name\":\"skull\",\"primitives\":[{\"attributes\":{\"POSITION\":0,\"NORMAL\":1},"
      "\"indices\":2,\"mode\":4}]}],"
      "\"accessors\":["
      "{\"bufferView\":0,\"componentType\":5126,\"count\":" +
      std::to_string(nv) + ",\"type\":\"VEC3\",\"min\":" + vec(lo) + ",\"max\":" + vec(hi) +
      "},"
      "{\"bufferView\":1,\"componentType\":5126,\"count\":" +
      std::to_string(nv) +
      ",\"type\":\"VEC3\"},"
      "{\"bufferView\":2,\"componentType\":5125,\"count\":" +
      std::to_string(ni) +
      ",\"type\":\"SCALAR\"}],"
      "\"bufferViews\":["
      "{\"buffer\":0,\"byteOffset\":0,\"byteLength\":" +
      sv +
      ",\"target\":34962},"
      "{\"buffer\":0,\"byteOffset\":" +
      sv + ",\"byteLength\":" + sv +
      ",\"target\":34962},"
      "{\"buffer\":0,\"byteOffset\":" +
      std::to_string(2 * vbytes) + ",\"byteLength\":" + std::to_string(ibytes) +
      ",\"target\":34963}],"
      "\"buffers\":[{\"byteLength\":" +
      std::to_string(bin.size()) + "}]}";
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
