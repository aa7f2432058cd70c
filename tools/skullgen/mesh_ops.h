// Clean-up and normals for marching-cubes output.
#pragma once

#include <cstddef>

#include "marching_cubes.h"
#include "trimesh.h"

namespace qs::skullgen {

// Drops connected pieces with fewer than min_tris triangles (crumbs where a thin feature touched
// only a few voxels) and renumbers the kept vertices in first-use order.
TriMesh drop_small_pieces(const TriMesh& mesh, std::size_t min_tris);

// Smooth normals: the normalised gradient of f (central differences, step eps) at each vertex.
void field_normals(TriMesh& mesh, const Field& f, float eps);

// Where a triangle's winding disagrees with the sum of its vertex normals (at creases the field's
// gradient can point across a small fold of the mesh), its vertices take the area-weighted mesh
// normal instead, and vertices still in a fold lean toward the faces that disagree. Returns how many
// triangles still disagree afterwards.
std::size_t fix_normals_against_winding(TriMesh& mesh);

// Number of connected pieces (vertices joined by triangles).
std::size_t count_pieces(const TriMesh& mesh);

}  // namespace qs::skullgen
