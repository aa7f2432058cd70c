#include "assets/gltf_scan.h"

#include <cstdint>
#include <cstring>
#include <utility>

namespace qs::assets {

namespace {

bool is_ws(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r';
}

// Index one past the closing quote of the string starting at `open` (or text.size() if unterminated).
std::size_t string_end(std::string_view text, std::size_t open) {
  std::size_t i = open + 1;
  while (i < text.size() && text[i] != '"') i += text[i] == '\\' ? 2 : 1;
  return i < text.size() ? i + 1 : text.size();
}

std::pair<std::size_t, std::size_t> line_column(std::string_view text, std::size_t offset) {
  std::size_t line = 1, column = 1;
  for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return {line, column};
}

std::uint32_t le32(std::string_view s, std::size_t at) {
  const auto* p = reinterpret_cast<const unsigned char*>(s.data() + at);
  return std::uint32_t(p[0]) | std::uint32_t(p[1]) << 8 | std::uint32_t(p[2]) << 16 |
         std::uint32_t(p[3]) << 24;
}

}  // namespace

JsonOutline scan_json_outline(std::string_view text) {
  JsonOutline out;
  int depth = 0;
  // Keys seen at depth 1 and 2: a string value at depth 2 under "asset" / "version" is the version.
  std::string_view key1, key2;
  for (std::size_t i = 0; i < text.size();) {
    const char c = text[i];
    if (c == '"') {
      const std::size_t end = string_end(text, i);
      const std::string_view s = text.substr(i + 1, end > i + 1 ? end - i - 2 : 0);
      std::size_t next = end;
      while (next < text.size() && is_ws(text[next])) ++next;
      const bool is_key = next < text.size() && text[next] == ':';
      if (is_key && depth == 1) key1 = s;
      if (is_key && depth == 2) key2 = s;
      if (!is_key && depth == 2 && key1 == "asset" && key2 == "version") out.asset_version = std::string(s);
      i = end;
      continue;
    }
    if (c == '[' || c == '{') {
      if (++depth > base::kMaxJsonDepth) {
        out.too_deep_at = line_column(text, i);
        return out;
      }
      if (depth == 2) key2 = {};
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
    ++i;
  }
  return out;
}

std::optional<std::string_view> glb_json_chunk(std::string_view glb, std::string& error) {
  if (glb.size() < 12 || std::memcmp(glb.data(), "glTF", 4) != 0) {
    error = "not a GLB file (wrong magic, expected 'glTF')";
    return std::nullopt;
  }
  const std::uint32_t version = le32(glb, 4), length = le32(glb, 8);
  if (version == 1) {
    error = "GLB version 1 (glTF 1.0) is not supported; only glTF 2.0 is";
    return std::nullopt;
  }
  if (version != 2) {
    error = "GLB version " + std::to_string(version) + " is not supported; only 2 (glTF 2.0) is";
    return std::nullopt;
  }
  if (length < 20) {
    error = "GLB header says the file has " + std::to_string(length) + " bytes, too few for any chunk";
    return std::nullopt;
  }
  if (length > glb.size()) {
    error = "GLB header says " + std::to_string(length) + " bytes but the file has " +
            std::to_string(glb.size()) + " (truncated?)";
    return std::nullopt;
  }
  // Every chunk: 8-byte header (length, type) and a payload that must end inside the container.
  const std::string_view body = glb.substr(12, length - 12);
  std::optional<std::string_view> json;
  for (std::size_t at = 0, index = 0; at < body.size(); ++index) {
    if (body.size() - at < 8) {
      error = "GLB chunk " + std::to_string(index) + " has a cut-off header";
      return std::nullopt;
    }
    const std::uint32_t chunk_len = le32(body, at), type = le32(body, at + 4);
    if (chunk_len > body.size() - at - 8) {
      error = "GLB chunk " + std::to_string(index) + " claims " + std::to_string(chunk_len) +
              " bytes, more than the container holds";
      return std::nullopt;
    }
    if (index == 0 && type != 0x4E4F534Au) {  // "JSON"
      error = "the first GLB chunk is not JSON";
      return std::nullopt;
    }
    if (index == 0) json = body.substr(at + 8, chunk_len);
    at += 8 + std::size_t(chunk_len);
  }
  if (!json) error = "GLB file has no JSON chunk";
  return json;
}

}  // namespace qs::assets
