// The properties every mesh a loader returns must have (what finalize_mesh promises the renderer),
// for the mesh fuzz targets.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>

#include <glm/geometric.hpp>

#include "assets/mesh.h"
#include "fuzz_util.h"

namespace qs::fuzz {

inline bool finite(glm::vec3 v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// Triangles in range, finite positions, unit normals and finite UVs for every vertex, finite bounds.
inline void check_mesh(const assets::Mesh& m) {
  const std::size_t n = m.positions.size();
  require(n > 0 && !m.indices.empty() && m.indices.size() % 3 == 0);
  require(m.normals.size() == n && m.uvs.size() == n);
  for (std::uint32_t i : m.indices) require(i < n);
  for (std::size_t i = 0; i < n; ++i) {
    require(finite(m.positions[i]) && finite(m.normals[i]));
    require(std::fabs(glm::length(m.normals[i]) - 1.0f) < 1e-3f);
    require(std::isfinite(m.uvs[i].x) && std::isfinite(m.uvs[i].y));
  }
  require(finite(m.bounds.min) && finite(m.bounds.max));
}

}  // namespace qs::fuzz
