#include "marching_cubes.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

#include "mc_table.h"

namespace qs::skullgen {

Grid sample(const Field& f, glm::vec3 lo, glm::vec3 hi, float h) {
  Grid g;
  g.h = h;
  g.origin = lo - glm::vec3(h);
  const glm::vec3 ext = hi - lo;
  g.nx = static_cast<int>(std::ceil(ext.x / h)) + 3;
  g.ny = static_cast<int>(std::ceil(ext.y / h)) + 3;
  g.nz = static_cast<int>(std::ceil(ext.z / h)) + 3;
  g.values.resize(static_cast<std::size_t>(g.nx) * g.ny * g.nz);
  const float eps = 0.02f * h;
  for (int k = 0; k < g.nz; ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i) {
        const glm::vec3 p =
            g.origin + h * glm::vec3(static_cast<float>(i), static_cast<float>(j), static_cast<float>(k));
        float v = f(p);
        if (std::abs(v) < eps) v = eps;
        // The outermost layer is forced outside so the surface is always closed.
        if (i == 0 || j == 0 || k == 0 || i == g.nx - 1 || j == g.ny - 1 || k == g.nz - 1)
          v = std::max(v, eps);
        g.values[g.index(i, j, k)] = v;
      }
  return g;
}

TriMesh marching_cubes(const Grid& g) {
  const McTable& table = mc_table();
  constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
  // Vertex id per grid edge: (index of the edge's lower corner) * 3 + axis.
  std::vector<std::uint32_t> edge_vertex(g.values.size() * 3, kNone);
  TriMesh mesh;

  auto vertex_on = [&](int i, int j, int k, int axis) {
    const std::size_t key = g.index(i, j, k) * 3 + static_cast<std::size_t>(axis);
    if (edge_vertex[key] != kNone) return edge_vertex[key];
    const int i1 = i + (axis == 0), j1 = j + (axis == 1), k1 = k + (axis == 2);
    const float a = g.values[g.index(i, j, k)], b = g.values[g.index(i1, j1, k1)];
    const float t = std::clamp(a / (a - b), 0.01f, 0.99f);
    glm::vec3 p(static_cast<float>(i), static_cast<float>(j), static_cast<float>(k));
    p[axis] += t;
    edge_vertex[key] = static_cast<std::uint32_t>(mesh.positions.size());
    mesh.positions.push_back(g.origin + g.h * p);
    return edge_vertex[key];
  };

  for (int k = 0; k + 1 < g.nz; ++k)
    for (int j = 0; j + 1 < g.ny; ++j)
      for (int i = 0; i + 1 < g.nx; ++i) {
        int cs = 0;
        for (int c = 0; c < 8; ++c)
          if (g.values[g.index(i + (c & 1), j + ((c >> 1) & 1), k + ((c >> 2) & 1))] < 0.0f) cs |= 1 << c;
        const auto& tris = table.tris[cs];
        if (tris.empty()) continue;
        std::array<std::uint32_t, 12> ids;
        ids.fill(kNone);
        for (std::uint8_t e : tris) {
          if (ids[e] != kNone) continue;
          const CubeEdge& ce = table.edges[e];
          const int bit = ce.a ^ ce.b;
          const int axis = bit == 1 ? 0 : (bit == 2 ? 1 : 2);
          ids[e] = vertex_on(i + (ce.a & 1), j + ((ce.a >> 1) & 1), k + ((ce.a >> 2) & 1), axis);
        }
        for (std::uint8_t e : tris) mesh.indices.push_back(ids[e]);
      }
  return mesh;
}

}  // namespace qs::skullgen
