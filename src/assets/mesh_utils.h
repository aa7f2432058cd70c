// Mesh post-processing shared by every loader: validation, normals, bounds, spherical UVs.
#pragma once

#include <string>

#include "assets/mesh.h"

namespace qs::assets {

// Axis-aligned box around all positions (zero box for an empty mesh).
Bounds compute_bounds(const Mesh& mesh);

// Smooth per-vertex normals: each triangle adds its area-weighted face normal to its three corners.
// Vertices at exactly the same position share one normal, so seams split only by UVs stay smooth.
// Vertices touched only by degenerate triangles get +y so that every normal is unit length.
void compute_normals(Mesh& mesh);

// Spherical projection around the bounds centre c, for models that come without UVs.
// With d = normalize(p − c):   u = 0.5 + atan2(d.z, d.x) / (2π)      (longitude around +y, in [0,1])
//                              v = acos(clamp(d.y, −1, 1)) / π        (polar angle: 0 at +y, 1 at −y)
// v grows downwards like image rows, so the texture's top row maps to the model's top.
// A vertex exactly at c gets (0.5, 0.5). Uses mesh.bounds, so compute the bounds first.
void spherical_uvs(Mesh& mesh);

// Renormalises given normals; those that are zero, NaN or Inf are replaced by compute_normals' value
// for that vertex, with one warning in mesh.warnings ("NAME: 3 of 1200 vertex normals are invalid ...").
void repair_normals(const std::string& name, Mesh& mesh);

// The common last step of every loader. Checks what the renderer relies on and throws
// LoadError("NAME: what is wrong") otherwise: at least one triangle, index count a multiple of 3,
// every index in range, finite positions, normals/uvs either absent or one per vertex, finite UVs.
// Then fills what is missing: normals (compute_normals) when absent, repairs given normals
// (repair_normals), bounds, and spherical UVs when absent.
void finalize_mesh(const std::string& name, Mesh& mesh);

}  // namespace qs::assets
