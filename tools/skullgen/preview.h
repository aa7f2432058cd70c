// A tiny CPU rasteriser for looking at the generated skull before the Vulkan renderer exists:
// orthographic views, z-buffer, Lambert shading under the book's three directional lights.
#pragma once

#include <filesystem>

#include "trimesh.h"

namespace qs::skullgen {

// Writes front.png, side.png, three_quarter.png, top.png, back.png, below.png, face.png (close-up)
// and the contact sheet views.png (front, side, three-quarter) into dir.
void write_previews(const TriMesh& mesh, const std::filesystem::path& dir);

}  // namespace qs::skullgen
