// Writes a TriMesh as a glTF 2.0 binary: one mesh, one primitive, POSITION (with min/max), NORMAL
// and u32 indices. The bytes depend only on the mesh: fixed float formatting, no time stamps.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include "trimesh.h"

namespace qs::skullgen {

std::vector<std::uint8_t> encode_glb(const TriMesh& mesh);
// Writes atomically (base/atomic_file.h), so a failed run never leaves half a file or a temporary behind.
void write_glb(const std::filesystem::path& path, const TriMesh& mesh);

}  // namespace qs::skullgen
