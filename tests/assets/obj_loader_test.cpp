#include "assets/obj_loader.h"

#include <gtest/gtest.h>

#include "support/errors.h"
#include "support/files.h"
#include "support/mesh_shapes.h"

namespace qs::assets {
namespace {

std::string error_of(const std::filesystem::path& p) {
  return test::error_of<LoadError>([&] { load_obj(p); });
}

TEST(ObjLoader, QuadIsTriangulatedAndCornersDeduplicated) {
  test::ScratchDir dir("obj_quad");
  // One quad and one triangle reusing two of its corners with the same normal and uv: 5 vertices.
  const auto p = dir.write("quad.obj",
                           "# unit quad facing +z\n"
                           "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\n"
                           "vn 0 0 1\n"
                           "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvt 0.5 0.25\n"
                           "f 1/1/1 2/2/1 3/3/1 4/4/1\n"
                           "f 2/2/1 5/5/1 3/3/1\n");
  const Mesh m = load_obj(p);
  EXPECT_EQ(m.positions.size(), 5u);
  EXPECT_EQ(m.indices.size(), 9u);
  EXPECT_DOUBLE_EQ(test::outward_fraction(m), 1.0);
  EXPECT_EQ(m.bounds.min, glm::vec3(0, 0, 0));
  EXPECT_EQ(m.bounds.max, glm::vec3(2, 1, 0));
  // OBJ's v points up, ours down: vt 0.5 0.25 becomes (0.5, 0.75).
  bool found = false;
  for (std::size_t i = 0; i < m.positions.size(); ++i)
    if (m.positions[i] == glm::vec3(2, 0, 0)) {
      found = true;
      EXPECT_FLOAT_EQ(m.uvs[i].x, 0.5f);
      EXPECT_FLOAT_EQ(m.uvs[i].y, 0.75f);
    }
  EXPECT_TRUE(found);
}

TEST(ObjLoader, MissingNormalsAndUvsAreComputed) {
  test::ScratchDir dir("obj_nonormals");
  const auto p = dir.write("tri.obj", "v 0 0 0\nv 0 0 -1\nv 1 0 0\nf 1 3 2\n");
  const Mesh m = load_obj(p);
  ASSERT_EQ(m.normals.size(), 3u);
  for (const glm::vec3& n : m.normals) EXPECT_NEAR(glm::distance(n, glm::vec3(0, 1, 0)), 0, 1e-6f);
  EXPECT_EQ(m.uvs.size(), 3u);
}

TEST(ObjLoader, NegativeIndicesAreRelative) {
  test::ScratchDir dir("obj_rel");
  const auto p = dir.write("tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\n");
  const Mesh m = load_obj(p);
  EXPECT_EQ(m.positions.size(), 3u);
  EXPECT_EQ(m.positions[2], glm::vec3(0, 1, 0));
}

TEST(ObjLoader, BadFilesGiveClearErrors) {
  test::ScratchDir dir("obj_bad");
  struct Case {
    const char* file;
    std::string text;
    const char* fragment;
  };
  const Case cases[] = {
      {"range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n", "does not exist"},
      {"normal.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//2\n", "normal that does not exist"},
      {"uv.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/1 3/7\n",
       "texture coordinate that does not exist"},
      {"empty.obj", "# nothing\n", "no triangles"},
      {"points.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n", "no triangles"},
      {"nan.obj", "v 0 0 0\nv 1 0 0\nv 0 1e999 0\nf 1 2 3\n", "non-finite position"},
  };
  for (const Case& c : cases) {
    const auto p = dir.write(c.file, c.text);
    const std::string what = error_of(p);
    EXPECT_EQ(what.rfind(p.string() + ": ", 0), 0u) << c.file << ": " << what;
    EXPECT_NE(what.find(c.fragment), std::string::npos) << c.file << ": " << what;
  }
  EXPECT_EQ(error_of(dir.path() / "missing.obj"),
            (dir.path() / "missing.obj").string() + ": cannot open file");
}

}  // namespace
}  // namespace qs::assets
