// glTF 2.0 (.gltf with external or embedded buffers, and .glb) through tinygltf.
#pragma once

#include <filesystem>
#include <span>
#include <string>
#include <string_view>

#include "assets/mesh.h"

namespace qs::assets {

// Merges every TRIANGLES primitive of every mesh reachable from the default scene (scene 0 if none is
// marked) into one Mesh, with the full node hierarchy's transform baked in (normals with the inverse
// transpose; triangles of mirrored nodes are re-wound so they stay counter-clockwise). Reads
// POSITION, NORMAL and TEXCOORD_0 and u8/u16/u32 or no indices. Normals missing from a primitive are
// computed for it; if any primitive lacks TEXCOORD_0 the whole mesh gets spherical UVs. Images are
// never decoded. Sparse accessors, other primitive modes, out-of-range accessors/buffer views, wrong
// component types and node cycles are refused, and so are glTF 1.0, required Draco/meshopt
// compression and JSON nested deeper than 64 levels. Buffers and images named by a URI are read only
// if they are regular files inside the model's folder (or one of `extra_roots`), each at most
// kMaxModelFileBytes; data: URIs work as usual. Throws LoadError("FILE: what is wrong").
Mesh load_gltf(const std::filesystem::path& path, std::span<const std::filesystem::path> extra_roots = {});

// The same from bytes already in memory (.gltf text or .glb, told apart by the GLB magic). `name`
// labels the errors; relative URIs resolve against `base_dir`, which is also the allowed folder.
Mesh parse_gltf(std::string_view bytes, const std::string& name, const std::filesystem::path& base_dir,
                std::span<const std::filesystem::path> extra_roots = {});

}  // namespace qs::assets
