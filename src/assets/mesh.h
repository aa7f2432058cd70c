// The one mesh type every loader produces and the renderer consumes. No Vulkan here.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace qs::assets {

struct Bounds {
  glm::vec3 min{0.0f};
  glm::vec3 max{0.0f};
};

// Conventions every loader converts to: +y up; positions are in the same world units and axes as the
// book's scene (x right, y up, z away from the default camera); winding is counter-clockwise around the
// outward normal, i.e. cross(b − a, c − a) points the same way as the vertex normals (glTF's rule).
// skull.txt (D3D, clockwise front in the book's left-handed view, same axes as ours) already satisfies
// that formula and is read with its indices as they are; see skull_txt.h for the worked example.
// uvs: (0,0) is the top-left of the image (glTF's rule; OBJ's v is flipped on load).
struct Mesh {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;      // same count as positions, unit length
  std::vector<glm::vec2> uvs;          // same count as positions
  std::vector<std::uint32_t> indices;  // triangle list
  Bounds bounds;
  // What the loader repaired, one line each ("FILE: what was wrong; what was done"), for the caller
  // to print. The mesh is usable as it is.
  std::vector<std::string> warnings;
};

// The most any loader reads from one model file (and from each file a glTF names): the limit is
// checked before reading, so a hostile size costs nothing.
inline constexpr std::uintmax_t kMaxModelFileBytes = std::uintmax_t(1) << 30;  // 1 GiB

// Thrown by every loader; what() is "FILE: what is wrong".
struct LoadError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace qs::assets
