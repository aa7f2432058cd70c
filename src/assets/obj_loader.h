// Wavefront OBJ through tinyobjloader: all shapes merged into one triangulated mesh.
#pragma once

#include <filesystem>

#include "assets/mesh.h"

namespace qs::assets {

// Polygons are triangulated; face corners with the same (position, normal, uv) index triple become one
// vertex. Normals are computed when any corner lacks one, spherical UVs when any corner lacks a uv.
// OBJ's v axis points up, ours (glTF's) down, so v is flipped. Throws LoadError("FILE: what is wrong").
Mesh load_obj(const std::filesystem::path& path);

}  // namespace qs::assets
