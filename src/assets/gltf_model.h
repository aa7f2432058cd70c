// The hardened way into tinygltf, shared by the glTF mesh loader and the animation importer (inside
// src/assets only: it exposes tinygltf's types).
#pragma once

#include <tiny_gltf.h>

#include <cstddef>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>

namespace qs::assets {

// Bytes of one component of an accessor's componentType (TINYGLTF_COMPONENT_TYPE_*); 0 for an unknown type.
inline std::size_t component_size(int component_type) {
  switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
      return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
      return 4;
    default:
      return 0;
  }
}

// A .gltf or .glb file's bytes (at most kMaxModelFileBytes, regular files only); a .glb without the GLB
// magic is refused. Throws LoadError("NAME: ...").
std::string read_gltf_file(const std::filesystem::path& path, const std::string& name);

// Checks JSON depth, glTF version and the GLB chunks before tinygltf parses; external buffers only from
// `base_dir` (or `extra_roots`), images never decoded. Throws LoadError("NAME: what is wrong").
tinygltf::Model read_gltf_model(std::string_view bytes, const std::string& name,
                                const std::filesystem::path& base_dir,
                                std::span<const std::filesystem::path> extra_roots = {});

}  // namespace qs::assets
