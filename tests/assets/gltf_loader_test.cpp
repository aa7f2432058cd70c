#include "assets/gltf_loader.h"

#include <gtest/gtest.h>

#include <cmath>

#include "support/errors.h"
#include "support/files.h"
#include "support/gltf_builder.h"
#include "support/mesh_shapes.h"

namespace qs::assets {
namespace {

using test::GltfBuilder;

const std::vector<float> kPos = {0, 0, 0, 1, 0, 0, 0, 1, 0};
const std::vector<float> kNrm = {0, 0, 1, 0, 0, 1, 0, 0, 1};
const std::vector<float> kUv = {0, 0, 1, 0, 0, 1};

// Adds POSITION, NORMAL, TEXCOORD_0 (accessors 0, 1, 2) of one counter-clockwise triangle facing +z.
void add_triangle(GltfBuilder& g) {
  g.accessor(g.view(kPos), 5126, 3, "VEC3", ",\"min\":[0,0,0],\"max\":[1,1,0]");
  g.accessor(g.view(kNrm), 5126, 3, "VEC3");
  g.accessor(g.view(kUv), 5126, 3, "VEC2");
}
const std::string kAttrs = "\"attributes\":{\"POSITION\":0,\"NORMAL\":1,\"TEXCOORD_0\":2}";

std::string one_node(const std::string& primitive, const std::string& node_extra = "") {
  return "\"meshes\":[{\"primitives\":[" + primitive + "]}],\"nodes\":[{\"mesh\":0" + node_extra +
         "}],\"scenes\":[{\"nodes\":[0]}],\"scene\":0";
}

std::string error_of(const std::filesystem::path& p) {
  return test::error_of<LoadError>([&] { load_gltf(p); });
}

void expect_near(glm::vec3 a, glm::vec3 b, const char* what) {
  EXPECT_NEAR(glm::distance(a, b), 0.0f, 1e-5f) << what << ": (" << a.x << "," << a.y << "," << a.z << ")";
}

TEST(GltfLoader, TriangleWithEveryIndexType) {
  test::ScratchDir dir("gltf_idx");
  const std::vector<Mesh> meshes = [&] {
    std::vector<Mesh> out;
    for (int component : {0, 5121, 5123, 5125}) {
      GltfBuilder g;
      add_triangle(g);
      std::string prim = "{" + kAttrs;
      if (component == 5121) g.accessor(g.view(std::vector<std::uint8_t>{0, 1, 2}), 5121, 3, "SCALAR");
      if (component == 5123) g.accessor(g.view(std::vector<std::uint16_t>{0, 1, 2}), 5123, 3, "SCALAR");
      if (component == 5125) g.accessor(g.view(std::vector<std::uint32_t>{0, 1, 2}), 5125, 3, "SCALAR");
      if (component) prim += ",\"indices\":3";
      prim += ",\"mode\":4}";
      out.push_back(load_gltf(dir.write("t" + std::to_string(component) + ".gltf", g.json(one_node(prim)))));
    }
    return out;
  }();
  for (const Mesh& m : meshes) {
    ASSERT_EQ(m.positions.size(), 3u);
    EXPECT_EQ(m.indices, (std::vector<std::uint32_t>{0, 1, 2}));
    expect_near(m.positions[1], {1, 0, 0}, "p1");
    expect_near(m.normals[2], {0, 0, 1}, "n2");
    EXPECT_EQ(m.uvs[2], glm::vec2(0, 1));
    EXPECT_EQ(m.bounds.max, glm::vec3(1, 1, 0));
  }
}

TEST(GltfLoader, NodeHierarchyTransformsPositionsAndNormals) {
  test::ScratchDir dir("gltf_nodes");
  GltfBuilder g;
  add_triangle(g);
  // Root: rotate 90 degrees about +y (quaternion x,y,z,w = 0, sin45, 0, cos45), then child: translate
  // (0, 0, 5) and scale x by 2. World = R * T * S.
  const std::string rest = "\"meshes\":[{\"primitives\":[{" + kAttrs +
                           "}]}],"
                           "\"nodes\":[{\"rotation\":[0,0.70710678,0,0.70710678],\"children\":[1]},"
                           "{\"mesh\":0,\"translation\":[0,0,5],\"scale\":[2,1,1]}],"
                           "\"scenes\":[{\"nodes\":[]},{\"nodes\":[0]}],\"scene\":1";
  const Mesh m = load_gltf(dir.write("h.gltf", g.json(rest)));
  // R maps x -> -z, z -> x.  p1 = (1,0,0): S -> (2,0,0), T -> (2,0,5), R -> (5,0,-2).
  expect_near(m.positions[0], {5, 0, 0}, "p0");
  expect_near(m.positions[1], {5, 0, -2}, "p1");
  expect_near(m.positions[2], {5, 1, 0}, "p2");
  expect_near(m.normals[0], {1, 0, 0}, "n0");  // +z rotated to +x
  EXPECT_DOUBLE_EQ(test::outward_fraction(m), 1.0);
}

TEST(GltfLoader, NonUniformScaleUsesInverseTransposeForNormals) {
  test::ScratchDir dir("gltf_invt");
  GltfBuilder g;
  // Triangle in the plane x + y = 1, normal (1,1,0)/sqrt2, wound counter-clockwise around it.
  const float s = 0.70710678f;
  g.accessor(g.view(std::vector<float>{1, 0, 0, 0, 1, 0, 1, 0, 1}), 5126, 3, "VEC3");
  g.accessor(g.view(std::vector<float>{s, s, 0, s, s, 0, s, s, 0}), 5126, 3, "VEC3");
  const Mesh m = load_gltf(dir.write(
      "s.gltf", g.json(one_node("{\"attributes\":{\"POSITION\":0,\"NORMAL\":1}}", ",\"scale\":[2,1,1]"))));
  // Scaled plane x/2 + y = 1 has normal (1/2, 1, 0) normalised.
  expect_near(m.normals[0], glm::normalize(glm::vec3(0.5f, 1, 0)), "n0");
  EXPECT_DOUBLE_EQ(test::outward_fraction(m), 1.0);
  EXPECT_EQ(m.uvs.size(), 3u);  // no TEXCOORD_0: spherical
}

TEST(GltfLoader, MirroringNodeKeepsCounterClockwiseWinding) {
  test::ScratchDir dir("gltf_mirror");
  GltfBuilder g;
  add_triangle(g);
  const Mesh m = load_gltf(dir.write("m.gltf", g.json(one_node("{" + kAttrs + "}", ",\"scale\":[-1,1,1]"))));
  expect_near(m.positions[1], {-1, 0, 0}, "p1");
  expect_near(m.normals[0], {0, 0, 1}, "n0");
  EXPECT_DOUBLE_EQ(test::outward_fraction(m), 1.0);
}

TEST(GltfLoader, MatrixNodeAndMergedPrimitivesAndComputedNormals) {
  test::ScratchDir dir("gltf_merge");
  GltfBuilder g;
  add_triangle(g);
  // Column-major matrix translating by (10, 0, 0); two primitives, the second without NORMAL.
  const std::string rest = "\"meshes\":[{\"primitives\":[{" + kAttrs +
                           "},{\"attributes\":{\"POSITION\":0}}]}],"
                           "\"nodes\":[{\"mesh\":0,\"matrix\":[1,0,0,0, 0,1,0,0, 0,0,1,0, 10,0,0,1]}],"
                           "\"scenes\":[{\"nodes\":[0]}]";
  const Mesh m = load_gltf(dir.write("g.gltf", g.json(rest)));
  ASSERT_EQ(m.positions.size(), 6u);
  EXPECT_EQ(m.indices, (std::vector<std::uint32_t>{0, 1, 2, 3, 4, 5}));
  expect_near(m.positions[4], {11, 0, 0}, "p4");
  for (const glm::vec3& n : m.normals) expect_near(n, {0, 0, 1}, "n");
}

TEST(GltfLoader, GlbAndExternalBinGiveTheSameMesh) {
  test::ScratchDir dir("gltf_glb");
  GltfBuilder g;
  add_triangle(g);
  g.accessor(g.view(std::vector<std::uint16_t>{0, 1, 2}), 5123, 3, "SCALAR");
  const std::string rest = one_node("{" + kAttrs + ",\"indices\":3}");
  const Mesh a = load_gltf(dir.write("a.glb", g.glb(rest)));
  dir.write("a.bin", g.bin);
  const Mesh b = load_gltf(dir.write("b.gltf", g.json(rest, "a.bin")));
  EXPECT_EQ(a.positions, b.positions);
  EXPECT_EQ(a.indices, b.indices);
  EXPECT_EQ(a.uvs, b.uvs);
  expect_near(a.positions[2], {0, 1, 0}, "p2");
}

TEST(GltfLoader, InterleavedStride) {
  test::ScratchDir dir("gltf_stride");
  GltfBuilder g;
  // x y z nx ny nz per vertex, 24-byte stride; the normal accessor starts 12 bytes in.
  const int v = g.view(std::vector<float>{0, 0, 0, 0, 0, 1, 1, 0, 0, 0, 0, 1, 0, 1, 0, 0, 0, 1}, 24);
  g.accessor(v, 5126, 3, "VEC3");
  g.accessor(v, 5126, 3, "VEC3", ",\"byteOffset\":12");
  const Mesh m =
      load_gltf(dir.write("i.gltf", g.json(one_node("{\"attributes\":{\"POSITION\":0,\"NORMAL\":1}}"))));
  expect_near(m.positions[2], {0, 1, 0}, "p2");
  expect_near(m.normals[1], {0, 0, 1}, "n1");
}

TEST(GltfLoader, NormalizedByteTexcoords) {
  test::ScratchDir dir("gltf_u8uv");
  GltfBuilder g;
  g.accessor(g.view(kPos), 5126, 3, "VEC3");
  g.accessor(g.view(std::vector<std::uint8_t>{0, 0, 255, 0, 0, 255, 0, 0}), 5121, 3, "VEC2",
             ",\"normalized\":true");
  const Mesh m =
      load_gltf(dir.write("u.gltf", g.json(one_node("{\"attributes\":{\"POSITION\":0,\"TEXCOORD_0\":1}}"))));
  EXPECT_EQ(m.uvs, (std::vector<glm::vec2>{{0, 0}, {1, 0}, {0, 1}}));
}

struct BadCase {
  const char* file;
  std::string bytes;
  const char* fragment;
};

TEST(GltfLoader, BadFilesGiveClearErrors) {
  test::ScratchDir dir("gltf_bad");
  std::vector<BadCase> cases;
  auto add = [&](const char* file, auto&& setup, const std::string& rest, const char* fragment) {
    GltfBuilder g;
    setup(g);
    cases.push_back({file, g.json(rest), fragment});
  };
  auto tri = [](GltfBuilder& g) { add_triangle(g); };
  const std::string plain = "{" + kAttrs + "}";
  add("lines.gltf", tri, one_node("{" + kAttrs + ",\"mode\":1}"), "mode 1 (LINES) is not supported");
  add("strip.gltf", tri, one_node("{" + kAttrs + ",\"mode\":5}"), "only TRIANGLES");
  add(
      "sparse.gltf",
      [](GltfBuilder& g) {
        add_triangle(g);
        g.accessors[0].insert(
            g.accessors[0].size() - 1,
            ",\"sparse\":{\"count\":1,\"indices\":{\"bufferView\":0,\"componentType\":5125},"
            "\"values\":{\"bufferView\":0}}");
      },
      one_node(plain), "sparse accessors are not supported");
  add(
      "past_view.gltf", [](GltfBuilder& g) { g.accessor(g.view(kPos), 5126, 4, "VEC3"); },
      one_node("{\"attributes\":{\"POSITION\":0}}"), "past the end of its bufferView");
  add(
      "huge_count.gltf", [](GltfBuilder& g) { g.accessor(g.view(kPos), 5126, 4000000000000u, "VEC3"); },
      one_node("{\"attributes\":{\"POSITION\":0}}"), "past the end of its bufferView");
  add(
      "offset_past_view.gltf",
      [](GltfBuilder& g) { g.accessor(g.view(kPos), 5126, 3, "VEC3", ",\"byteOffset\":4"); },
      one_node("{\"attributes\":{\"POSITION\":0}}"), "past the end of its bufferView");
  add(
      "past_buffer.gltf",
      [](GltfBuilder& g) {
        g.accessor(g.view(kPos), 5126, 3, "VEC3");
        g.views[0] = "{\"buffer\":0,\"byteOffset\":8,\"byteLength\":36}";
      },
      one_node("{\"attributes\":{\"POSITION\":0}}"), "past the end of its buffer");
  add(
      "stride.gltf", [](GltfBuilder& g) { g.accessor(g.view(kPos, 8), 5126, 3, "VEC3"); },
      one_node("{\"attributes\":{\"POSITION\":0}}"), "byteStride");
  add(
      "ushort_pos.gltf",
      [](GltfBuilder& g) { g.accessor(g.view(std::vector<std::uint16_t>(9)), 5123, 3, "VEC3"); },
      one_node("{\"attributes\":{\"POSITION\":0}}"), "float expected");
  add(
      "vec2_pos.gltf", [](GltfBuilder& g) { g.accessor(g.view(kPos), 5126, 3, "VEC2"); },
      one_node("{\"attributes\":{\"POSITION\":0}}"), "expected 3");
  add(
      "float_idx.gltf",
      [](GltfBuilder& g) {
        add_triangle(g);
        g.accessor(g.view(std::vector<float>{0, 1, 2}), 5126, 3, "SCALAR");
      },
      one_node("{" + kAttrs + ",\"indices\":3}"), "indices must be unsigned");
  add(
      "idx_range.gltf",
      [](GltfBuilder& g) {
        add_triangle(g);
        g.accessor(g.view(std::vector<std::uint16_t>{0, 1, 3}), 5123, 3, "SCALAR");
      },
      one_node("{" + kAttrs + ",\"indices\":3}"), "index 3 is out of range");
  add("bad_accessor.gltf", tri, one_node("{\"attributes\":{\"POSITION\":7}}"), "accessor index out of range");
  add("no_position.gltf", tri, one_node("{\"attributes\":{\"NORMAL\":1}}"), "no POSITION");
  add(
      "count_mismatch.gltf",
      [](GltfBuilder& g) {
        add_triangle(g);
        g.accessor(g.view(std::vector<float>{0, 0, 1}), 5126, 1, "VEC3");
      },
      one_node("{\"attributes\":{\"POSITION\":0,\"NORMAL\":3}}"), "NORMAL count differs");
  add(
      "nan.gltf",
      [](GltfBuilder& g) {
        g.accessor(g.view(std::vector<float>{0, 0, 0, 1, 0, 0, 0, NAN, 0}), 5126, 3, "VEC3");
      },
      one_node("{\"attributes\":{\"POSITION\":0}}"), "non-finite position");
  add("cycle.gltf", tri,
      "\"meshes\":[{\"primitives\":[" + plain +
          "]}],\"nodes\":[{\"mesh\":0,\"children\":[1]},{\"children\":[0]}],\"scenes\":[{\"nodes\":[0]}]",
      "appears twice");
  add("bad_node.gltf", tri,
      "\"meshes\":[{\"primitives\":[" + plain + "]}],\"nodes\":[],\"scenes\":[{\"nodes\":[3]}]",
      "out of range");
  add("no_scene.gltf", tri, "\"meshes\":[{\"primitives\":[" + plain + "]}]", "no scene");
  add("empty_scene.gltf", tri, "\"scenes\":[{\"nodes\":[]}]", "no triangles");
  cases.push_back({"garbage.gltf", "{ this is not json", ""});
  cases.push_back({"wrong_magic.glb", "gLTF\2\0\0\0", "wrong magic"});
  {
    GltfBuilder g;
    add_triangle(g);
    const std::string glb = g.glb(one_node(plain));
    cases.push_back({"truncated.glb", glb.substr(0, glb.size() - 20), ""});
    cases.push_back({"short_header.glb", glb.substr(0, 10), ""});
    cases.push_back({"missing_bin.gltf", g.json(one_node(plain), "gone.bin"), "gone.bin"});
  }
  for (const BadCase& c : cases) {
    const auto p = dir.write(c.file, c.bytes);
    const std::string what = error_of(p);
    EXPECT_EQ(what.rfind(p.string() + ": ", 0), 0u) << c.file << ": " << what;
    EXPECT_GT(what.size(), p.string().size() + 4) << c.file;
    EXPECT_NE(what.find(c.fragment), std::string::npos) << c.file << ": " << what;
  }
}

}  // namespace
}  // namespace qs::assets
