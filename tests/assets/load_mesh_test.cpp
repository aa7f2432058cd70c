#include "assets/load_mesh.h"

#include <gtest/gtest.h>

#include "assets/skull_txt.h"
#include "support/files.h"
#include "support/gltf_builder.h"
#include "support/mesh_shapes.h"

namespace qs::assets {
namespace {

const char* kObj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";

std::string gltf_triangle(bool glb) {
  test::GltfBuilder g;
  g.accessor(g.view(std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0}), 5126, 3, "VEC3");
  const std::string rest =
      "\"meshes\":[{\"primitives\":[{\"attributes\":{\"POSITION\":0}}]}],\"nodes\":[{\"mesh\":0}],"
      "\"scenes\":[{\"nodes\":[0]}]";
  return glb ? g.glb(rest) : g.json(rest);
}

TEST(LoadMesh, PicksLoaderByExtension) {
  test::ScratchDir dir("dispatch_ext");
  write_skull_txt(dir.path() / "s.TXT", test::icosphere(1));
  EXPECT_EQ(load_mesh(dir.path() / "s.TXT").positions.size(), 42u);
  EXPECT_EQ(load_mesh(dir.write("m.obj", kObj)).positions.size(), 3u);
  EXPECT_EQ(load_mesh(dir.write("m.gltf", gltf_triangle(false))).positions.size(), 3u);
  EXPECT_EQ(load_mesh(dir.write("m.GLB", gltf_triangle(true))).positions.size(), 3u);
}

TEST(LoadMesh, PicksLoaderByContentWithoutKnownExtension) {
  test::ScratchDir dir("dispatch_content");
  write_skull_txt(dir.path() / "skull.mesh", test::icosphere(0));
  EXPECT_EQ(load_mesh(dir.path() / "skull.mesh").positions.size(), 12u);
  EXPECT_EQ(load_mesh(dir.write("a.model", kObj)).positions.size(), 3u);
  EXPECT_EQ(load_mesh(dir.write("b.model", gltf_triangle(false))).positions.size(), 3u);
  EXPECT_EQ(load_mesh(dir.write("c", gltf_triangle(true))).positions.size(), 3u);
}

TEST(LoadMesh, UnknownOrMissingFile) {
  test::ScratchDir dir("dispatch_bad");
  const auto p = dir.write("x.dat", "\x01\x02 binary junk");
  EXPECT_THROW(
      {
        try {
          load_mesh(p);
        } catch (const LoadError& e) {
          EXPECT_EQ(std::string(e.what()).rfind(p.string() + ": unknown mesh format", 0), 0u) << e.what();
          throw;
        }
      },
      LoadError);
  EXPECT_THROW(load_mesh(dir.path() / "nope.obj"), LoadError);
  EXPECT_THROW(load_mesh(dir.path()), LoadError);  // a directory
}

// The project's skull (committed, made by tools/skullgen) through the product's loader.
TEST(LoadMesh, ProjectSkullIsSane) {
  const std::filesystem::path p = std::filesystem::path(QS_SOURCE_DIR) / "assets/models/skull.glb";
  const Mesh m = load_mesh(p);
  EXPECT_GT(m.positions.size(), 1000u);
  EXPECT_GT(m.indices.size(), 3000u);
  EXPECT_EQ(m.normals.size(), m.positions.size());
  EXPECT_EQ(m.uvs.size(), m.positions.size());
  const glm::vec3 size = m.bounds.max - m.bounds.min;
  for (int a = 0; a < 3; ++a) {
    EXPECT_GT(size[a], 0.5f) << "axis " << a;
    EXPECT_LT(size[a], 50.0f) << "axis " << a;
  }
  EXPECT_GT(test::outward_fraction(m), 0.95);
}

}  // namespace
}  // namespace qs::assets
