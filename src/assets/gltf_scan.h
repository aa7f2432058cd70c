// Checks on a glTF file's bytes made before tinygltf sees them, for what tinygltf 2.7 handles badly:
// deep JSON (it converts `extras` and `extensions` recursively, so ~15,000 nested arrays overflow the
// stack), the GLB container's chunk lengths (it reads past a BIN chunk that claims the last 8 bytes),
// and glTF 1.0 files (it reports unrelated missing fields). Plain byte scans, no JSON tree.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include "base/json_depth.h"

namespace qs::assets {

struct JsonOutline {
  // Set when arrays/objects nest deeper than base::kMaxJsonDepth: 1-based line and column (bytes) of
  // the bracket that went one level too deep.
  std::optional<std::pair<std::size_t, std::size_t>> too_deep_at;
  // The string value of the top-level "asset" object's "version", as written; empty if absent.
  std::string asset_version;
};

// One pass that understands strings (brackets inside them do not count) and nothing else: it does
// not validate the JSON, tinygltf does that afterwards.
JsonOutline scan_json_outline(std::string_view json);

// The JSON chunk of a GLB container, after checking the header and every chunk's length against the
// container; on failure nullopt and `error` says what is wrong (e.g. "GLB version 1 ...").
std::optional<std::string_view> glb_json_chunk(std::string_view glb, std::string& error);

}  // namespace qs::assets
