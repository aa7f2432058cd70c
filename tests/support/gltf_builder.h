// Writes small glTF files for the loader tests: one buffer, views and accessors added by hand, and the
// rest of the JSON (meshes, nodes, scenes) given as text so tests can also write broken files.
#pragma once

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace qs::test {

inline std::string base64(const std::string& in) {
  static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  std::size_t i = 0;
  for (; i + 2 < in.size(); i += 3) {
    const unsigned v = (unsigned char)in[i] << 16 | (unsigned char)in[i + 1] << 8 | (unsigned char)in[i + 2];
    out += {k[v >> 18], k[(v >> 12) & 63], k[(v >> 6) & 63], k[v & 63]};
  }
  if (i + 1 == in.size()) {
    const unsigned v = (unsigned char)in[i] << 16;
    out += {k[v >> 18], k[(v >> 12) & 63], '=', '='};
  } else if (i + 2 == in.size()) {
    const unsigned v = (unsigned char)in[i] << 16 | (unsigned char)in[i + 1] << 8;
    out += {k[v >> 18], k[(v >> 12) & 63], k[(v >> 6) & 63], '='};
  }
  return out;
}

struct GltfBuilder {
  std::string bin;
  std::vector<std::string> views, accessors;

  template <typename T>
  int view(const std::vector<T>& data, int stride = 0) {
    while (bin.size() % 4) bin += '\0';
    const std::size_t offset = bin.size();
    bin.append(reinterpret_cast<const char*>(data.data()), data.size() * sizeof(T));
    views.push_back("{\"buffer\":0,\"byteOffset\":" + std::to_string(offset) +
                    ",\"byteLength\":" + std::to_string(data.size() * sizeof(T)) +
                    (stride ? ",\"byteStride\":" + std::to_string(stride) : std::string()) + "}");
    return int(views.size() - 1);
  }
  // type: "SCALAR", "VEC2", "VEC3"; component: 5121 u8, 5123 u16, 5125 u32, 5126 float.
  int accessor(int view, int component, std::size_t count, const char* type, const std::string& extra = "") {
    accessors.push_back("{\"bufferView\":" + std::to_string(view) +
                        ",\"componentType\":" + std::to_string(component) +
                        ",\"count\":" + std::to_string(count) + ",\"type\":\"" + type + "\"" + extra + "}");
    return int(accessors.size() - 1);
  }
  static std::string join(const std::vector<std::string>& v) {
    std::string s;
    for (std::size_t i = 0; i < v.size(); ++i) s += (i ? "," : "") + v[i];
    return s;
  }
  // uri: "" for a GLB's BIN chunk, "data" for an embedded base64 buffer, otherwise a file name.
  std::string json(const std::string& rest, const std::string& uri = "data") const {
    std::string buffer = "{\"byteLength\":" + std::to_string(bin.size());
    if (uri == "data")
      buffer += ",\"uri\":\"data:application/octet-stream;base64," + base64(bin) + "\"";
    else if (!uri.empty())
      buffer += ",\"uri\":\"" + uri + "\"";
    buffer += "}";
    return "{\"asset\":{\"version\":\"2.0\"},\"buffers\":[" + buffer + "],\"bufferViews\":[" + join(views) +
           "],\"accessors\":[" + join(accessors) + "]," + rest + "}";
  }
  // A GLB container: 12-byte header, JSON chunk, BIN chunk, each padded to 4 bytes.
  std::string glb(const std::string& rest) const {
    std::string j = json(rest, "");
    while (j.size() % 4) j += ' ';
    std::string b = bin;
    while (b.size() % 4) b += '\0';
    auto u32 = [](std::uint32_t v) { return std::string(reinterpret_cast<const char*>(&v), 4); };
    return "glTF" + u32(2) + u32(std::uint32_t(12 + 8 + j.size() + 8 + b.size())) +
           u32(std::uint32_t(j.size())) + "JSON" + j + u32(std::uint32_t(b.size())) + "BIN" +
           std::string(1, '\0') + b;
  }
};

}  // namespace qs::test
