// The generator's working mesh: welded vertices, unit normals, CCW triangles.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

namespace qs::skullgen {

struct TriMesh {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;
  std::vector<std::uint32_t> indices;

  // Appends other's vertices and triangles (re-indexed) as a separate part.
  void append(const TriMesh& other);
};

}  // namespace qs::skullgen
