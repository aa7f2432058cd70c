// The text mesh format of Luna's DX12 book ("skull.txt"):
//   VertexCount: N
//   TriangleCount: M
//   VertexList (pos, normal)
//   {
//     N lines "px py pz nx ny nz"
//   }
//   TriangleList
//   {
//     M lines "i0 i1 i2" (zero-based)
//   }
//
// Winding: the file is D3D data, clockwise-front in a left-handed view (camera looks along +z, x right,
// y up). Our world keeps exactly those axes (mesh.h), and mesh.h's rule is the formula
// cross(b − a, c − a) ∥ outward normal. D3D's clockwise-front triangles already satisfy that formula:
// a front face a=(0,0,0), b=(0,1,0), c=(1,0,0) seen from a camera at −z is clockwise on screen
// (up, then right), and cross(b − a, c − a) = (0,0,−1) points back at that camera, i.e. outwards.
// ("Swap the winding" is only needed together with a z flip when moving to right-handed axes, which we
// do not do.) So positions, normals and indices are kept exactly as in the file, both ways.
#pragma once

#include <filesystem>
#include <string_view>

#include "assets/mesh.h"

namespace qs::assets {

// Reads a skull.txt file. Tolerates CRLF, tabs, any run of whitespace, 3-digit exponents
// ("2.0857e-005"). The result has no UVs in the file, so finalize_mesh gives it spherical UVs.
// Throws LoadError("FILE: what is wrong").
Mesh load_skull_txt(const std::filesystem::path& path);
// Same, from text already in memory; name is used in error messages.
Mesh parse_skull_txt(std::string_view text, const std::string& name);

// Writes mesh.positions/normals/indices (UVs are not part of the format) with the shortest float text
// that reads back to the same value. Atomic (base/atomic_file.h): a hidden temporary, then rename.
// Throws std::runtime_error naming the file.
void write_skull_txt(const std::filesystem::path& path, const Mesh& mesh);

}  // namespace qs::assets
