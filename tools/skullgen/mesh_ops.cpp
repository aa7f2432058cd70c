#include "mesh_ops.h"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <numeric>
#include <vector>

#include <glm/geometric.hpp>

namespace qs::skullgen {
namespace {

struct UnionFind {
  std::vector<std::uint32_t> parent;
  explicit UnionFind(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0u); }
  std::uint32_t find(std::uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  void join(std::uint32_t a, std::uint32_t b) {
    a = find(a);
    b = find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
};

UnionFind pieces(const TriMesh& mesh) {
  UnionFind uf(mesh.positions.size());
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    uf.join(mesh.indices[t], mesh.indices[t + 1]);
    uf.join(mesh.indices[t], mesh.indices[t + 2]);
  }
  return uf;
}

}  // namespace

void TriMesh::append(const TriMesh& other) {
  const auto base = static_cast<std::uint32_t>(positions.size());
  positions.insert(positions.end(), other.positions.begin(), other.positions.end());
  normals.insert(normals.end(), other.normals.begin(), other.normals.end());
  for (std::uint32_t i : other.indices) indices.push_back(base + i);
}

TriMesh drop_small_pieces(const TriMesh& mesh, std::size_t min_tris) {
  UnionFind uf = pieces(mesh);
  std::vector<std::size_t> tri_count(mesh.positions.size(), 0);
  for (std::size_t t = 0; t < mesh.indices.size(); t += 3) ++tri_count[uf.find(mesh.indices[t])];
  constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
  std::vector<std::uint32_t> remap(mesh.positions.size(), kNone);
  TriMesh out;
  for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
    if (tri_count[uf.find(mesh.indices[t])] < min_tris) continue;
    for (int c = 0; c < 3; ++c) {
      const std::uint32_t v = mesh.indices[t + c];
      if (remap[v] == kNone) {
        remap[v] = static_cast<std::uint32_t>(out.positions.size());
        out.positions.push_back(mesh.positions[v]);
        if (!mesh.normals.empty()) out.normals.push_back(mesh.normals[v]);
      }
      out.indices.push_back(remap[v]);
    }
  }
  return out;
}

void field_normals(TriMesh& mesh, const Field& f, float eps) {
  mesh.normals.resize(mesh.positions.size());
  const glm::vec3 dx(eps, 0, 0), dy(0, eps, 0), dz(0, 0, eps);
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    const glm::vec3 p = mesh.positions[i];
    const glm::vec3 g(f(p + dx) - f(p - dx), f(p + dy) - f(p - dy), f(p + dz) - f(p - dz));
    const float len = glm::length(g);
    mesh.normals[i] = len > 0.0f ? g / len : glm::vec3(0, 1, 0);
  }
}

std::size_t fix_normals_against_winding(TriMesh& mesh) {
  std::vector<glm::vec3> area_weighted(mesh.positions.size(), glm::vec3(0.0f));
  auto face = [&](std::size_t t) {
    const glm::vec3 a = mesh.positions[mesh.indices[t]], b = mesh.positions[mesh.indices[t + 1]],
                    c = mesh.positions[mesh.indices[t + 2]];
    return glm::cross(b - a, c - a);
  };
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3)
    for (int c = 0; c < 3; ++c) area_weighted[mesh.indices[t + c]] += face(t);
  auto disagrees = [&](std::size_t t) {
    const glm::vec3 sum =
        mesh.normals[mesh.indices[t]] + mesh.normals[mesh.indices[t + 1]] + mesh.normals[mesh.indices[t + 2]];
    return glm::dot(face(t), sum) <= 0.0f;
  };
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3)
    if (disagrees(t))
      for (int c = 0; c < 3; ++c) {
        const std::uint32_t v = mesh.indices[t + c];
        mesh.normals[v] = glm::normalize(area_weighted[v]);
      }
  // What is left sits in tiny folds: lean those vertices toward the offending face until it agrees.
  for (int pass = 0; pass < 8; ++pass)
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3)
      if (disagrees(t))
        for (int c = 0; c < 3; ++c) {
          const std::uint32_t v = mesh.indices[t + c];
          mesh.normals[v] = glm::normalize(mesh.normals[v] + glm::normalize(face(t)));
        }
  std::size_t left = 0;
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) left += disagrees(t);
  return left;
}

std::size_t count_pieces(const TriMesh& mesh) {
  UnionFind uf = pieces(mesh);
  std::vector<bool> used(mesh.positions.size(), false);
  for (std::uint32_t i : mesh.indices) used[i] = true;
  std::size_t n = 0;
  for (std::uint32_t v = 0; v < used.size(); ++v)
    if (used[v] && uf.find(v) == v) ++n;
  return n;
}

}  // namespace qs::skullgen
