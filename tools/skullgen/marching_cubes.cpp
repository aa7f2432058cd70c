#include "marching_cubes.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

#include "mc_table.h"

namespace qs::skullgen {

namespace {

// Exact samples are needed only near the surface: the field is a distance estimate, so a block of
// kBlock^3 voxels whose corners are all further than kSafety block diagonals from the surface lies
// wholly on one side of it, and its inner samples only need the right sign.
constexpr int kBlock = 4;
constexpr float kSafety = 2.0f;

float sample_at(const Field& f, const Grid& g, int i, int j, int k, float eps) {
  const glm::vec3 p =
      g.origin + g.h * glm::vec3(static_cast<float>(i), static_cast<float>(j), static_cast<float>(k));
  float v = f(p);
  if (std::abs(v) < eps) v = eps;
  // The outermost layer is forced outside so the surface is always closed.
  if (i == 0 || j == 0 || k == 0 || i == g.nx - 1 || j == g.ny - 1 || k == g.nz - 1) v = std::max(v, eps);
  return v;
}

}  // namespace

Grid sample(const Field& f, glm::vec3 lo, glm::vec3 hi, float h) {
  Grid g;
  g.h = h;
  g.origin = lo - glm::vec3(h);
  const glm::vec3 ext = hi - lo;
  g.nx = static_cast<int>(std::ceil(ext.x / h)) + 3;
  g.ny = static_cast<int>(std::ceil(ext.y / h)) + 3;
  g.nz = static_cast<int>(std::ceil(ext.z / h)) + 3;
  g.values.assign(static_cast<std::size_t>(g.nx) * g.ny * g.nz, 0.0f);
  std::vector<bool> done(g.values.size(), false);
  const float eps = 0.02f * h;
  auto at = [&](int i, int j, int k) {
    const std::size_t n = g.index(i, j, k);
    if (!done[n]) {
      g.values[n] = sample_at(f, g, i, j, k, eps);
      done[n] = true;
    }
    return g.values[n];
  };
  const float far = kSafety * std::sqrt(3.0f) * static_cast<float>(kBlock) * h;
  for (int k0 = 0; k0 + 1 < g.nz; k0 += kBlock)
    for (int j0 = 0; j0 + 1 < g.ny; j0 += kBlock)
      for (int i0 = 0; i0 + 1 < g.nx; i0 += kBlock) {
        const int i1 = std::min(i0 + kBlock, g.nx - 1), j1 = std::min(j0 + kBlock, g.ny - 1),
                  k1 = std::min(k0 + kBlock, g.nz - 1);
        float lo_v = std::numeric_limits<float>::max(), hi_v = -lo_v;
        for (int c = 0; c < 8; ++c) {
          const float v = at(c & 1 ? i1 : i0, c & 2 ? j1 : j0, c & 4 ? k1 : k0);
          lo_v = std::min(lo_v, v);
          hi_v = std::max(hi_v, v);
        }
        const bool outside = lo_v > far, inside = hi_v < -far;
        for (int k = k0; k <= k1; ++k)
          for (int j = j0; j <= j1; ++j)
            for (int i = i0; i <= i1; ++i) {
              const std::size_t n = g.index(i, j, k);
              if (done[n]) continue;
              if (outside || inside) {
                g.values[n] = outside ? far : -far;
                done[n] = true;
              } else {
                at(i, j, k);
              }
            }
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
