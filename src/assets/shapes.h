// Procedural meshes for the demo scene (the roles of Luna's GeometryGenerator, written from scratch):
// all in the conventions of assets/mesh.h (+y up, CCW around the outward normal, unit normals), with
// D3D/Vulkan texture coordinates (origin top-left, v grows downwards). No Vulkan here.
#pragma once

#include <cstdint>

#include "assets/mesh.h"

namespace qs::assets {

// Flat grid in the xz-plane (normal +y), centred at the origin: `width` along x, `depth` along z, with
// `rows` vertices along z and `cols` along x (rows, cols >= 2). uv spans [0,1]², u along +x, v along -z.
Mesh make_grid(float width, float depth, std::uint32_t rows, std::uint32_t cols);
// Axis-aligned box centred at the origin; 24 vertices (4 per face, so every face has its own normal)
// and each face's uv spans [0,1]² as seen from outside, upright.
Mesh make_box(float width, float height, float depth);
// Truncated cone along y, centred at the origin (y from -height/2 to +height/2), with caps.
// `slices` around, `stacks` along y; the side's uv has u around (seam duplicated), v from top (0) down.
Mesh make_cylinder(float bottom_radius, float top_radius, float height, std::uint32_t slices,
                   std::uint32_t stacks);
// UV sphere centred at the origin: `slices` around y, `stacks` from pole to pole (both >= 3 / >= 2).
Mesh make_sphere(float radius, std::uint32_t slices, std::uint32_t stacks);

}  // namespace qs::assets
