#include "mc_table.h"

#include <stdexcept>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

namespace qs::skullgen {
namespace {

glm::vec3 corner_pos(int c) {
  return glm::vec3(c & 1, (c >> 1) & 1, (c >> 2) & 1);
}

using EdgeOf = std::array<std::array<int, 8>, 8>;  // edge_of[a][b]: the edge between corners a and b, or -1
using Faces = std::array<std::array<int, 4>, 6>;

// Numbers the cube's 12 edges (t.edges) and returns the corner-pair -> edge lookup.
EdgeOf number_edges(McTable& t) {
  EdgeOf edge_of;
  for (auto& row : edge_of) row.fill(-1);
  int n = 0;
  for (int a = 0; a < 8; ++a)
    for (int bit = 1; bit < 8; bit <<= 1)
      if (!(a & bit)) {
        t.edges[n] = {a, a | bit};
        edge_of[a][a | bit] = edge_of[a | bit][a] = n;
        ++n;
      }
  return edge_of;
}

// The six faces, corners listed counter-clockwise as seen from outside the cube.
Faces cube_faces() {
  Faces faces{};
  int f = 0;
  for (int axis = 0; axis < 3; ++axis) {
    const int u = 1 << ((axis + 1) % 3), v = 1 << ((axis + 2) % 3), w = 1 << axis;
    const std::array<int, 4> ring{0, u, u | v, v};  // CCW around +axis because u x v = +axis
    for (int side = 0; side < 2; ++side) {
      for (int k = 0; k < 4; ++k) {
        const int c = ring[side ? k : (4 - k) % 4];
        faces[f][k] = side ? (c | w) : c;
      }
      ++f;
    }
  }
  return faces;
}

// next[e]: the crossing that follows crossing e along its loop, for corner set cs.
std::array<int, 12> crossing_loops(int cs, const Faces& faces, const EdgeOf& edge_of) {
  auto inside = [cs](int c) { return ((cs >> c) & 1) != 0; };
  std::array<int, 12> next;
  next.fill(-1);
  for (const auto& face : faces) {
    // A segment runs from an inside->outside crossing (walking CCW) back to the nearest
    // outside->inside crossing before it; seen from outside, the inside corners lie on its left.
    for (int k = 0; k < 4; ++k) {
      const int c0 = face[k], c1 = face[(k + 1) % 4];
      if (!(inside(c0) && !inside(c1))) continue;
      for (int j = 1; j < 4; ++j) {
        const int d0 = face[(k - j + 4) % 4], d1 = face[(k - j + 5) % 4];
        if (!inside(d0) && inside(d1)) {
          next[edge_of[c0][c1]] = edge_of[d0][d1];
          break;
        }
      }
    }
  }
  return next;
}

// Each loop of crossings as a fan of triangles (edge indices, three per triangle).
std::vector<std::uint8_t> triangulate(const std::array<int, 12>& next) {
  std::vector<std::uint8_t> tris;
  std::array<bool, 12> used{};
  for (int start = 0; start < 12; ++start) {
    if (next[start] < 0 || used[start]) continue;
    std::vector<int> loop;
    for (int e = start; !used[e]; e = next[e]) {
      if (e < 0) throw std::logic_error("mc_table: open loop");
      used[e] = true;
      loop.push_back(e);
    }
    for (std::size_t i = 1; i + 1 < loop.size(); ++i) {
      tris.push_back(static_cast<std::uint8_t>(loop[0]));
      tris.push_back(static_cast<std::uint8_t>(loop[i]));
      tris.push_back(static_cast<std::uint8_t>(loop[i + 1]));
    }
  }
  return tris;
}

// Fix the global winding once, from the case with only corner 0 inside: the outward normal there
// points along (1, 1, 1).
void fix_winding(McTable& t) {
  const auto& tri = t.tris[1];
  auto mid = [&](int e) { return 0.5f * (corner_pos(t.edges[e].a) + corner_pos(t.edges[e].b)); };
  const glm::vec3 nrm = glm::cross(mid(tri[1]) - mid(tri[0]), mid(tri[2]) - mid(tri[0]));
  if (glm::dot(nrm, glm::vec3(1.0f)) < 0.0f)
    for (auto& list : t.tris)
      for (std::size_t i = 0; i + 2 < list.size(); i += 3) std::swap(list[i + 1], list[i + 2]);
}

McTable build() {
  McTable t{};
  const EdgeOf edge_of = number_edges(t);
  const Faces faces = cube_faces();
  for (int cs = 0; cs < 256; ++cs) t.tris[cs] = triangulate(crossing_loops(cs, faces, edge_of));
  fix_winding(t);
  return t;
}

}  // namespace

const McTable& mc_table() {
  static const McTable table = build();
  return table;
}

}  // namespace qs::skullgen
