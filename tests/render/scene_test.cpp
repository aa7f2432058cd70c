// The scene's conventions without a GPU: the picture's orientation (LH view, Vulkan y-down clip
// space), which winding is front-facing after the mirror, the procedural shapes, and the layout.
#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>

#include "assets/shapes.h"
#include "render/scene.h"

namespace {

using qs::render::Camera;

glm::vec3 to_ndc(glm::vec3 world) {
  const Camera cam;
  const glm::vec4 c =
      qs::render::projection_matrix(cam, 4.0f / 3.0f) * qs::render::view_matrix(cam) * glm::vec4(world, 1);
  return glm::vec3(c) / c.w;
}

TEST(SceneOrientation, WorldMinusXIsOnTheLeft) {
  EXPECT_LT(to_ndc({-7, 0, 0}).x, -0.1f);
  EXPECT_GT(to_ndc({7, 0, 0}).x, 0.1f);
  EXPECT_NEAR(to_ndc({0, 2, 10}).x, 0.0f, 1e-6f);
}

TEST(SceneOrientation, UpIsTopOfTheFramebuffer) {
  // Vulkan framebuffer y grows downwards: a point above the eye has negative NDC y.
  EXPECT_LT(to_ndc({0, 5, 0}).y, 0.0f);
  EXPECT_GT(to_ndc({0, -1, 0}).y, 0.0f);
}

TEST(SceneOrientation, DepthIsZeroToOne) {
  EXPECT_NEAR(to_ndc({0, 2, -15 + 1}).z, 0.0f, 1e-5f);     // near plane
  EXPECT_NEAR(to_ndc({0, 2, -15 + 1000}).z, 1.0f, 1e-4f);  // far plane
}

// Vulkan's rasterizer computes a = -1/2 sum(x_i y_{i+1} - x_{i+1} y_i) in framebuffer coordinates;
// a < 0 is "clockwise". A face pointing at the camera (CCW around its outward normal, mesh.h) must
// come out clockwise, matching the pipeline's VK_FRONT_FACE_CLOCKWISE.
TEST(SceneOrientation, CameraFacingTriangleIsClockwiseInFramebuffer) {
  const glm::vec3 a{0, 0, 0}, b{0, 1, 0}, c{1, 0, 0};  // cross(b-a, c-a) = -z: faces the camera at z = -15
  ASSERT_LT(glm::cross(b - a, c - a).z, 0.0f);
  const glm::vec3 p[3] = {to_ndc(a), to_ndc(b), to_ndc(c)};
  float sum = 0;
  for (int i = 0; i < 3; ++i) sum += p[i].x * p[(i + 1) % 3].y - p[(i + 1) % 3].x * p[i].y;
  EXPECT_LT(-0.5f * sum, 0.0f);
}

void expect_well_formed(const qs::assets::Mesh& m) {
  ASSERT_EQ(m.normals.size(), m.positions.size());
  ASSERT_EQ(m.uvs.size(), m.positions.size());
  ASSERT_EQ(m.indices.size() % 3, 0u);
  for (const glm::vec3& n : m.normals) EXPECT_NEAR(glm::length(n), 1.0f, 1e-5f);
  for (std::size_t t = 0; t < m.indices.size(); t += 3) {
    const glm::vec3 a = m.positions[m.indices[t]], b = m.positions[m.indices[t + 1]],
                    c = m.positions[m.indices[t + 2]];
    const glm::vec3 n = m.normals[m.indices[t]] + m.normals[m.indices[t + 1]] + m.normals[m.indices[t + 2]];
    EXPECT_GT(glm::dot(glm::cross(b - a, c - a), n), 0.0f) << "triangle " << t / 3 << " is wound clockwise";
  }
}

TEST(Shapes, GridMatchesTheBook) {
  const auto g = qs::assets::make_grid(20, 30, 60, 40);
  EXPECT_EQ(g.positions.size(), 60u * 40u);
  EXPECT_EQ(g.indices.size(), 59u * 39u * 6u);
  EXPECT_FLOAT_EQ(g.bounds.min.x, -10);
  EXPECT_FLOAT_EQ(g.bounds.max.z, 15);
  expect_well_formed(g);
}

TEST(Shapes, BoxHasFourVerticesPerFace) {
  const auto b = qs::assets::make_box(1, 1, 1);
  EXPECT_EQ(b.positions.size(), 24u);
  EXPECT_EQ(b.indices.size(), 36u);
  EXPECT_FLOAT_EQ(b.bounds.max.y, 0.5f);
  expect_well_formed(b);
}

TEST(Shapes, CylinderAndSphere) {
  const auto c = qs::assets::make_cylinder(0.5f, 0.3f, 3.0f, 20, 20);
  EXPECT_FLOAT_EQ(c.bounds.min.y, -1.5f);
  EXPECT_FLOAT_EQ(c.bounds.max.y, 1.5f);
  EXPECT_NEAR(c.bounds.max.x, 0.5f, 1e-6f);
  expect_well_formed(c);
  const auto s = qs::assets::make_sphere(0.5f, 20, 20);
  EXPECT_NEAR(s.bounds.max.y, 0.5f, 1e-6f);
  EXPECT_NEAR(s.bounds.min.y, -0.5f, 1e-6f);
  for (const glm::vec3& p : s.positions) EXPECT_NEAR(glm::length(p), 0.5f, 1e-5f);
  expect_well_formed(s);
}

TEST(Scene, QuatDemoLayout) {
  const auto s = qs::render::make_quat_demo_scene(qs::assets::make_sphere(1, 8, 4));
  ASSERT_EQ(s.items.size(), 1u + 1u + 1u + 10u + 10u);
  int animated = 0, columns = 0;
  for (const auto& it : s.items) {
    animated += it.animated;
    if (it.mesh == 2) {
      ++columns;
      EXPECT_FLOAT_EQ(std::abs(it.world[3].x), 5.0f);
      EXPECT_FLOAT_EQ(it.world[3].y, 1.5f);
      EXPECT_LE(std::abs(it.world[3].z), 10.0f);
      EXPECT_FLOAT_EQ(it.tex_transform[0][0], 1.5f);
      EXPECT_FLOAT_EQ(it.tex_transform[1][1], 2.0f);
    }
  }
  EXPECT_EQ(animated, 1);
  EXPECT_EQ(columns, 10);
  EXPECT_FLOAT_EQ(s.camera.eye.z, -15.0f);
}

}  // namespace
