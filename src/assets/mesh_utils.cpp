#include "assets/mesh_utils.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>
#include <unordered_map>

#include <glm/geometric.hpp>

namespace qs::assets {
namespace {

bool finite(const glm::vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}
bool finite(const glm::vec2& v) {
  return std::isfinite(v.x) && std::isfinite(v.y);
}

// Exact bit pattern of a position, so that welding only merges truly identical points (+0 and -0 are
// folded together by adding 0.0f first).
struct PosKey {
  std::uint32_t x, y, z;
  bool operator==(const PosKey&) const = default;
};
struct PosKeyHash {
  std::size_t operator()(const PosKey& k) const {
    std::uint64_t h = k.x * 0x9E3779B97F4A7C15ull;
    h ^= (h >> 29) + k.y * 0xBF58476D1CE4E5B9ull;
    h ^= (h >> 31) + k.z * 0x94D049BB133111EBull;
    return static_cast<std::size_t>(h ^ (h >> 32));
  }
};
PosKey key_of(const glm::vec3& p) {
  PosKey k{};
  const float x = p.x + 0.0f, y = p.y + 0.0f, z = p.z + 0.0f;
  std::memcpy(&k.x, &x, 4);
  std::memcpy(&k.y, &y, 4);
  std::memcpy(&k.z, &z, 4);
  return k;
}

bool usable_normal(const glm::vec3& v) {
  const float len = glm::length(v);
  return finite(v) && len > 1e-12f && std::isfinite(len);
}

}  // namespace

void repair_normals(const std::string& name, Mesh& mesh) {
  std::size_t bad = 0, first_bad = 0;
  for (std::size_t i = 0; i < mesh.normals.size(); ++i) {
    if (usable_normal(mesh.normals[i])) {
      mesh.normals[i] = glm::normalize(mesh.normals[i]);
    } else if (bad++ == 0) {
      first_bad = i;
    }
  }
  if (bad == 0) return;
  // Real-world files have the odd zero or NaN normal; one of them is no reason to refuse the mesh.
  Mesh computed;
  computed.positions = mesh.positions;
  computed.indices = mesh.indices;
  compute_normals(computed);
  for (std::size_t i = 0; i < mesh.normals.size(); ++i)
    if (!usable_normal(mesh.normals[i])) mesh.normals[i] = computed.normals[i];
  mesh.warnings.push_back(name + ": " + std::to_string(bad) + " of " + std::to_string(mesh.normals.size()) +
                          " vertex normals are invalid (zero, NaN or Inf; the first is vertex " +
                          std::to_string(first_bad) + "); recomputed them from the triangles");
}

Bounds compute_bounds(const Mesh& mesh) {
  if (mesh.positions.empty()) return {};
  Bounds b{mesh.positions[0], mesh.positions[0]};
  for (const glm::vec3& p : mesh.positions) {
    b.min = glm::min(b.min, p);
    b.max = glm::max(b.max, p);
  }
  return b;
}

void compute_normals(Mesh& mesh) {
  const std::size_t n = mesh.positions.size();
  // group[i] = the first vertex with the same position as vertex i.
  std::vector<std::uint32_t> group(n);
  std::unordered_map<PosKey, std::uint32_t, PosKeyHash> first;
  first.reserve(n);
  for (std::size_t i = 0; i < n; ++i)
    group[i] = first.try_emplace(key_of(mesh.positions[i]), static_cast<std::uint32_t>(i)).first->second;

  std::vector<glm::dvec3> sum(n, glm::dvec3(0.0));
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const std::uint32_t a = mesh.indices[t], b = mesh.indices[t + 1], c = mesh.indices[t + 2];
    const glm::dvec3 pa(mesh.positions[a]), pb(mesh.positions[b]), pc(mesh.positions[c]);
    // Unnormalised cross product = twice the area times the unit normal: area weighting for free.
    const glm::dvec3 face = glm::cross(pb - pa, pc - pa);
    sum[group[a]] += face;
    sum[group[b]] += face;
    sum[group[c]] += face;
  }
  mesh.normals.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const glm::dvec3 s = sum[group[i]];
    const double len = glm::length(s);
    mesh.normals[i] = len > 0.0 && std::isfinite(len) ? glm::vec3(s / len) : glm::vec3(0.0f, 1.0f, 0.0f);
  }
}

void spherical_uvs(Mesh& mesh) {
  const glm::vec3 centre = 0.5f * (mesh.bounds.min + mesh.bounds.max);
  constexpr double kPi = std::numbers::pi;
  mesh.uvs.resize(mesh.positions.size());
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    const glm::dvec3 d = glm::dvec3(mesh.positions[i]) - glm::dvec3(centre);
    const double len = glm::length(d);
    if (!(len > 0.0)) {
      mesh.uvs[i] = glm::vec2(0.5f);
      continue;
    }
    const glm::dvec3 u = d / len;
    mesh.uvs[i] = glm::vec2(static_cast<float>(0.5 + std::atan2(u.z, u.x) / (2.0 * kPi)),
                            static_cast<float>(std::acos(std::clamp(u.y, -1.0, 1.0)) / kPi));
  }
}

void finalize_mesh(const std::string& name, Mesh& mesh) {
  const std::size_t n = mesh.positions.size();
  if (n == 0 || mesh.indices.empty()) throw LoadError(name + ": mesh has no triangles");
  if (mesh.indices.size() % 3 != 0)
    throw LoadError(name + ": index count " + std::to_string(mesh.indices.size()) +
                    " is not a multiple of 3");
  if (n > 0xFFFFFFFFull) throw LoadError(name + ": too many vertices for 32-bit indices");
  for (std::size_t i = 0; i < mesh.indices.size(); ++i)
    if (mesh.indices[i] >= n)
      throw LoadError(name + ": triangle " + std::to_string(i / 3) + " uses vertex " +
                      std::to_string(mesh.indices[i]) + " but there are only " + std::to_string(n));
  for (std::size_t i = 0; i < n; ++i)
    if (!finite(mesh.positions[i]))
      throw LoadError(name + ": vertex " + std::to_string(i) + " has a non-finite position (NaN or Inf)");
  if (!mesh.normals.empty()) {
    if (mesh.normals.size() != n) throw LoadError(name + ": normal count differs from vertex count");
    repair_normals(name, mesh);
  } else {
    compute_normals(mesh);
  }
  if (!mesh.uvs.empty()) {
    if (mesh.uvs.size() != n) throw LoadError(name + ": UV count differs from vertex count");
    for (std::size_t i = 0; i < n; ++i)
      if (!finite(mesh.uvs[i]))
        throw LoadError(name + ": vertex " + std::to_string(i) + " has a non-finite UV");
  }
  mesh.bounds = compute_bounds(mesh);
  if (mesh.uvs.empty()) spherical_uvs(mesh);
}

}  // namespace qs::assets
