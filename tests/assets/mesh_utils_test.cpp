#include "assets/mesh_utils.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "support/mesh_shapes.h"

namespace qs::assets {
namespace {

Mesh triangle() {
  Mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  m.indices = {0, 1, 2};
  return m;
}

TEST(MeshUtils, IcosphereHelperIsOutwardCounterClockwise) {
  EXPECT_DOUBLE_EQ(test::outward_fraction(test::icosphere(0)), 1.0);
  EXPECT_DOUBLE_EQ(test::outward_fraction(test::icosphere(2)), 1.0);
  EXPECT_EQ(test::icosphere(2).positions.size(), 162u);  // 10 * 4^2 + 2
}

TEST(MeshUtils, BoundsEnclosePoints) {
  Mesh m;
  m.positions = {{1, -2, 3}, {-4, 5, 0.5f}, {0, 0, -6}};
  const Bounds b = compute_bounds(m);
  EXPECT_EQ(b.min, glm::vec3(-4, -2, -6));
  EXPECT_EQ(b.max, glm::vec3(1, 5, 3));
}

TEST(MeshUtils, NormalOfCounterClockwiseTriangleIsPlusZ) {
  Mesh m = triangle();
  compute_normals(m);
  ASSERT_EQ(m.normals.size(), 3u);
  for (const glm::vec3& n : m.normals) EXPECT_NEAR(glm::distance(n, glm::vec3(0, 0, 1)), 0.0f, 1e-6f);
}

TEST(MeshUtils, NormalsAreAreaWeightedAndWeldedByPosition) {
  // Two triangles sharing the edge (0,0,0)-(1,0,0), folded by 90 degrees; the second copy of the shared
  // vertices is separate (as if split by a UV seam) but must get the same normal.
  Mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 0}, {1, 0, 0}, {0, 0, -2}};
  m.indices = {0, 1, 2, 3, 4, 5};
  compute_normals(m);
  // Face normals +z (area 0.5) and +y (area 1): shared vertices get normalize(0, 1, 0.5).
  const glm::vec3 expect = glm::normalize(glm::vec3(0, 1, 0.5f));
  for (int i : {0, 1, 3, 4}) EXPECT_NEAR(glm::distance(m.normals[i], expect), 0.0f, 1e-6f) << i;
  EXPECT_NEAR(glm::distance(m.normals[2], glm::vec3(0, 0, 1)), 0.0f, 1e-6f);
  EXPECT_NEAR(glm::distance(m.normals[5], glm::vec3(0, 1, 0)), 0.0f, 1e-6f);
}

TEST(MeshUtils, ComputedSphereNormalsPointOutwards) {
  Mesh m = test::icosphere(3, glm::vec3(2, 3, 4), 5.0f);
  m.normals.clear();
  compute_normals(m);
  for (std::size_t i = 0; i < m.positions.size(); ++i) {
    const glm::vec3 radial = glm::normalize(m.positions[i] - glm::vec3(2, 3, 4));
    EXPECT_GT(glm::dot(m.normals[i], radial), 0.999f);
    EXPECT_NEAR(glm::length(m.normals[i]), 1.0f, 1e-5f);
  }
}

TEST(MeshUtils, SphericalUvsFollowDocumentedFormula) {
  // Points on a box around centre (10, 20, 30); expected values worked out by hand from the formula.
  Mesh m;
  const glm::vec3 c(10, 20, 30);
  m.positions = {c + glm::vec3(1, 0, 0),  c + glm::vec3(0, 0, 1),  c + glm::vec3(0, 1, 0),
                 c + glm::vec3(0, -1, 0), c + glm::vec3(0, 0, -1), c + glm::vec3(-1, 0, 0),
                 c + glm::vec3(1, 1, 0)};
  m.bounds = compute_bounds(m);
  ASSERT_EQ(0.5f * (m.bounds.min + m.bounds.max), c);
  spherical_uvs(m);
  const float e = 1e-6f;
  EXPECT_NEAR(m.uvs[0].x, 0.5f, e);   // +x: atan2(0, 1) = 0
  EXPECT_NEAR(m.uvs[0].y, 0.5f, e);   // equator
  EXPECT_NEAR(m.uvs[1].x, 0.75f, e);  // +z: atan2(1, 0) = pi/2
  EXPECT_NEAR(m.uvs[2].y, 0.0f, e);   // top
  EXPECT_NEAR(m.uvs[3].y, 1.0f, e);   // bottom
  EXPECT_NEAR(m.uvs[4].x, 0.25f, e);  // -z
  EXPECT_NEAR(m.uvs[5].x, 1.0f, e);   // -x: atan2(+0, -1) = pi
  EXPECT_NEAR(m.uvs[6].y, 0.25f, e);  // 45 degrees above the equator
}

TEST(MeshUtils, FinalizeFillsEverythingMissing) {
  Mesh m = triangle();
  finalize_mesh("t", m);
  EXPECT_EQ(m.normals.size(), 3u);
  EXPECT_EQ(m.uvs.size(), 3u);
  EXPECT_EQ(m.bounds.max, glm::vec3(1, 1, 0));
  m.normals = {{0, 0, 3}, {0, 0, 2}, {0, 0, 0.5f}};
  finalize_mesh("t", m);
  for (const glm::vec3& n : m.normals) EXPECT_FLOAT_EQ(glm::length(n), 1.0f);
}

void expect_error(Mesh m, const std::string& fragment) {
  try {
    finalize_mesh("bad.mesh", m);
    ADD_FAILURE() << "no error, expected: " << fragment;
  } catch (const LoadError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("bad.mesh: ", 0), 0u) << what;
    EXPECT_NE(what.find(fragment), std::string::npos) << what;
  }
}

TEST(MeshUtils, FinalizeRejectsBrokenMeshes) {
  expect_error(Mesh{}, "no triangles");
  Mesh m = triangle();
  m.indices = {0, 1};
  expect_error(m, "not a multiple of 3");
  m = triangle();
  m.indices = {0, 1, 3};
  expect_error(m, "uses vertex 3");
  m = triangle();
  m.positions[1].y = std::numeric_limits<float>::quiet_NaN();
  expect_error(m, "non-finite position");
  m = triangle();
  m.positions[2].x = std::numeric_limits<float>::infinity();
  expect_error(m, "non-finite position");
  m = triangle();
  m.normals = {{0, 0, 1}};
  expect_error(m, "normal count");
  m = triangle();
  m.uvs = {{0, 0}, {0, std::nanf("")}, {1, 1}};
  expect_error(m, "non-finite UV");
}

// One bad normal does not refuse the mesh: it is recomputed from the triangles, with one warning.
TEST(MeshUtils, InvalidNormalsAreRecomputedWithAWarning) {
  Mesh m = test::icosphere(1);
  const std::vector<glm::vec3> given = m.normals;
  m.normals[5] = glm::vec3(0.0f);
  m.normals[9] = glm::vec3(std::nanf(""), 0.0f, 1.0f);
  m.normals[20] = glm::vec3(0.0f, std::numeric_limits<float>::infinity(), 0.0f);
  m.normals[7] *= 3.0f;  // merely unnormalised: kept, normalised
  finalize_mesh("spider.obj", m);
  ASSERT_EQ(m.warnings.size(), 1u);
  EXPECT_EQ(m.warnings[0],
            "spider.obj: 3 of 42 vertex normals are invalid (zero, NaN or Inf; the first is vertex 5); "
            "recomputed them from the triangles");
  // The sphere's true normal is the direction from the centre; computed ones are close to it.
  for (std::size_t i : {5u, 9u, 20u}) EXPECT_GT(glm::dot(m.normals[i], given[i]), 0.98f) << i;
  EXPECT_FLOAT_EQ(glm::length(m.normals[7]), 1.0f);
  EXPECT_NEAR(glm::distance(m.normals[7], given[7]), 0.0f, 1e-6f);
  EXPECT_NEAR(glm::distance(m.normals[0], given[0]), 0.0f, 1e-6f);
  Mesh clean = test::icosphere(1);
  finalize_mesh("clean", clean);
  EXPECT_TRUE(clean.warnings.empty());
}

}  // namespace
}  // namespace qs::assets
