// glTF 2.0 (.gltf with external or embedded buffers, and .glb) through tinygltf.
#pragma once

#include <filesystem>

#include "assets/mesh.h"

namespace qs::assets {

// Merges every TRIANGLES primitive of every mesh reachable from the default scene (scene 0 if none is
// marked) into one Mesh, with the full node hierarchy's transform baked in (normals with the inverse
// transpose; triangles of mirrored nodes are re-wound so they stay counter-clockwise). Reads
// POSITION, NORMAL and TEXCOORD_0 and u8/u16/u32 or no indices. Normals missing from a primitive are
// computed for it; if any primitive lacks TEXCOORD_0 the whole mesh gets spherical UVs. Images are
// never decoded. Sparse accessors, other primitive modes, out-of-range accessors/buffer views, wrong
// component types and node cycles are refused. Throws LoadError("FILE: what is wrong").
Mesh load_gltf(const std::filesystem::path& path);

}  // namespace qs::assets
