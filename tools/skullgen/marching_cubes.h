// A sampled scalar field on a regular grid and its marching-cubes iso-surface at 0.
#pragma once

#include <cstddef>
#include <functional>
#include <vector>

#include <glm/vec3.hpp>

#include "trimesh.h"

namespace qs::skullgen {

using Field = std::function<float(glm::vec3)>;

struct Grid {
  glm::vec3 origin{0.0f};
  float h = 1.0f;  // voxel size
  int nx = 0, ny = 0, nz = 0;
  std::vector<float> values;  // x fastest, then y, then z
  std::size_t index(int i, int j, int k) const { return (static_cast<std::size_t>(k) * ny + j) * nx + i; }
};

// Samples f on the grid covering [lo, hi] (plus one voxel of padding each side). f must be a
// distance estimate (|gradient| <= 2): far from the surface only the sign is kept, and f is evaluated
// exactly only in blocks near it. Values within a small fraction of a voxel of zero are pushed
// outside so no surface vertex lands on a grid corner, which keeps every triangle away from zero area.
Grid sample(const Field& f, glm::vec3 lo, glm::vec3 hi, float h);

// Triangulates the zero set (negative = inside). One vertex per crossed grid edge, so vertices
// are welded by construction; normals are left empty.
TriMesh marching_cubes(const Grid& grid);

}  // namespace qs::skullgen
