#include "assets/shapes.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <glm/geometric.hpp>

#include "assets/mesh_utils.h"

namespace qs::assets {
namespace {

constexpr float kPi = 3.14159265358979323846f;

std::uint32_t add_vertex(Mesh& m, glm::vec3 p, glm::vec3 n, glm::vec2 uv) {
  m.positions.push_back(p);
  m.normals.push_back(glm::normalize(n));
  m.uvs.push_back(uv);
  return static_cast<std::uint32_t>(m.positions.size() - 1);
}

// Appends triangle (a, b, c), flipped if needed so cross(b − a, c − a) agrees with the vertex normals:
// the winding rule of mesh.h holds by construction instead of by careful index order.
void add_triangle(Mesh& m, std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  const glm::vec3 face = glm::cross(m.positions[b] - m.positions[a], m.positions[c] - m.positions[a]);
  const glm::vec3 n = m.normals[a] + m.normals[b] + m.normals[c];
  if (glm::dot(face, n) < 0.0f) std::swap(b, c);
  m.indices.insert(m.indices.end(), {a, b, c});
}

// Two triangles for the quad a-b-c-d (in order around its edge).
void add_quad(Mesh& m, std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) {
  add_triangle(m, a, b, c);
  add_triangle(m, a, c, d);
}

}  // namespace

Mesh make_grid(float width, float depth, std::uint32_t rows, std::uint32_t cols) {
  if (rows < 2 || cols < 2) throw std::invalid_argument("make_grid: needs at least 2x2 vertices");
  Mesh m;
  for (std::uint32_t i = 0; i < rows; ++i) {
    const float v = float(i) / float(rows - 1);
    const float z = 0.5f * depth - v * depth;  // row 0 is the far edge: v = 0 at the top of the texture
    for (std::uint32_t j = 0; j < cols; ++j) {
      const float u = float(j) / float(cols - 1);
      add_vertex(m, {-0.5f * width + u * width, 0.0f, z}, {0, 1, 0}, {u, v});
    }
  }
  for (std::uint32_t i = 0; i + 1 < rows; ++i)
    for (std::uint32_t j = 0; j + 1 < cols; ++j) {
      const std::uint32_t a = i * cols + j;
      add_quad(m, a, a + 1, a + cols + 1, a + cols);
    }
  m.bounds = compute_bounds(m);
  return m;
}

Mesh make_box(float width, float height, float depth) {
  Mesh m;
  const glm::vec3 half{0.5f * width, 0.5f * height, 0.5f * depth};
  // Each face: outward normal and the axis that is "up" in its texture. "Right" follows from the
  // left-handed view of the face from outside (looking along −n): right = n × up.
  const glm::vec3 faces[6][2] = {{{0, 0, -1}, {0, 1, 0}}, {{0, 0, 1}, {0, 1, 0}}, {{-1, 0, 0}, {0, 1, 0}},
                                 {{1, 0, 0}, {0, 1, 0}},  {{0, 1, 0}, {0, 0, 1}}, {{0, -1, 0}, {0, 0, 1}}};
  for (const auto& f : faces) {
    const glm::vec3 n = f[0], up = f[1], right = glm::cross(n, up);
    std::uint32_t idx[4];
    const glm::vec2 corners[4] = {
        {0, 1}, {1, 1}, {1, 0}, {0, 0}};  // uv: bottom-left, bottom-right, top-right, top-left
    for (int k = 0; k < 4; ++k) {
      const glm::vec2 uv = corners[k];
      const glm::vec3 p = (n + right * (2.0f * uv.x - 1.0f) + up * (1.0f - 2.0f * uv.y)) * half;
      idx[k] = add_vertex(m, p, n, uv);
    }
    add_quad(m, idx[0], idx[1], idx[2], idx[3]);
  }
  m.bounds = compute_bounds(m);
  return m;
}

Mesh make_cylinder(float bottom_radius, float top_radius, float height, std::uint32_t slices,
                   std::uint32_t stacks) {
  if (slices < 3 || stacks < 1)
    throw std::invalid_argument("make_cylinder: needs >= 3 slices and >= 1 stack");
  Mesh m;
  // Side: the normal of a cone leans towards +y by (r_bottom − r_top)/height.
  const float lean = (bottom_radius - top_radius) / height;
  for (std::uint32_t i = 0; i <= stacks; ++i) {
    const float s = float(i) / float(stacks);
    const float y = -0.5f * height + s * height;
    const float r = bottom_radius + s * (top_radius - bottom_radius);
    for (std::uint32_t j = 0; j <= slices; ++j) {
      const float a = 2.0f * kPi * float(j) / float(slices);
      const float c = std::cos(a), sn = std::sin(a);
      add_vertex(m, {r * c, y, r * sn}, {c, lean, sn}, {float(j) / float(slices), 1.0f - s});
    }
  }
  const std::uint32_t ring = slices + 1;
  for (std::uint32_t i = 0; i < stacks; ++i)
    for (std::uint32_t j = 0; j < slices; ++j) {
      const std::uint32_t a = i * ring + j;
      add_quad(m, a, a + 1, a + ring + 1, a + ring);
    }
  // Caps: a centre vertex and their own ring (normals ±y), uv a disc in [0,1]².
  for (int side = 0; side < 2; ++side) {
    const float y = side ? 0.5f * height : -0.5f * height;
    const float r = side ? top_radius : bottom_radius;
    const glm::vec3 n{0, side ? 1.0f : -1.0f, 0};
    const std::uint32_t centre = add_vertex(m, {0, y, 0}, n, {0.5f, 0.5f});
    for (std::uint32_t j = 0; j <= slices; ++j) {
      const float a = 2.0f * kPi * float(j) / float(slices);
      const float c = std::cos(a), sn = std::sin(a);
      add_vertex(m, {r * c, y, r * sn}, n, {0.5f + 0.5f * c, 0.5f - 0.5f * sn});
    }
    for (std::uint32_t j = 0; j < slices; ++j) add_triangle(m, centre, centre + 1 + j, centre + 2 + j);
  }
  m.bounds = compute_bounds(m);
  return m;
}

Mesh make_sphere(float radius, std::uint32_t slices, std::uint32_t stacks) {
  if (slices < 3 || stacks < 2) throw std::invalid_argument("make_sphere: needs >= 3 slices and >= 2 stacks");
  Mesh m;
  // Rings from the north pole (phi = 0) to the south pole (phi = pi); the poles get one vertex per
  // slice so every triangle there has its own u.
  for (std::uint32_t i = 0; i <= stacks; ++i) {
    const float phi = kPi * float(i) / float(stacks);
    for (std::uint32_t j = 0; j <= slices; ++j) {
      const float theta = 2.0f * kPi * float(j) / float(slices);
      const glm::vec3 n{std::sin(phi) * std::cos(theta), std::cos(phi), std::sin(phi) * std::sin(theta)};
      add_vertex(m, radius * n, n, {float(j) / float(slices), float(i) / float(stacks)});
    }
  }
  const std::uint32_t ring = slices + 1;
  for (std::uint32_t i = 0; i < stacks; ++i)
    for (std::uint32_t j = 0; j < slices; ++j) {
      const std::uint32_t a = i * ring + j, b = a + 1, c = a + ring + 1, d = a + ring;
      if (i == 0)
        add_triangle(m, a, c, d);  // the quad's top edge is the pole
      else if (i + 1 == stacks)
        add_triangle(m, a, b, c);  // the bottom edge is the pole
      else
        add_quad(m, a, b, c, d);
    }
  m.bounds = compute_bounds(m);
  return m;
}

}  // namespace qs::assets
