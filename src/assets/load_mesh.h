// Mesh loading entry point: picks the loader by extension (.obj, .gltf, .glb, .txt) or, failing that,
// by content (glTF magic, "VertexCount:" header). Throws LoadError("FILE: what is wrong").
#pragma once

#include <filesystem>

#include "assets/mesh.h"

namespace qs::assets {
Mesh load_mesh(const std::filesystem::path& path);
}  // namespace qs::assets
