// Wavefront OBJ through tinyobjloader: all shapes merged into one triangulated mesh.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "assets/mesh.h"

namespace qs::assets {

// Polygons are triangulated; face corners with the same (position, normal, uv) index triple become one
// vertex. Normals are computed when any corner lacks one, spherical UVs when any corner lacks a uv.
// OBJ's v axis points up, ours (glTF's) down, so v is flipped. Only v, vn, vt, f, o and g lines are
// read: materials are not used, so mtllib never makes the loader open another file.
// Throws LoadError("FILE: what is wrong").
Mesh load_obj(const std::filesystem::path& path);
// The same from text in memory; `name` labels the errors.
Mesh parse_obj(std::string_view text, const std::string& name);

}  // namespace qs::assets
