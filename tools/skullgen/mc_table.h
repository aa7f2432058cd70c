// The marching-cubes case table, derived at start-up instead of typed in: for each of the 256 corner
// sign patterns the crossing points on the cube's faces are joined into closed loops, which are then
// fanned into triangles. Each face's segments depend only on that face's four corners (ambiguous faces
// always separate the inside corners), so neighbouring cubes agree and the surface has no cracks.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

namespace qs::skullgen {

// Corner c of the unit cube sits at (c & 1, (c >> 1) & 1, (c >> 2) & 1).
struct CubeEdge {
  int a, b;  // corner indices, a < b, differing in exactly one bit
};

struct McTable {
  std::array<CubeEdge, 12> edges;
  // tris[case] holds edge indices, three per triangle, wound counter-clockwise around the normal
  // that points from the inside corners (bit set in case) to the outside ones.
  std::array<std::vector<std::uint8_t>, 256> tris;
};

const McTable& mc_table();

}  // namespace qs::skullgen
