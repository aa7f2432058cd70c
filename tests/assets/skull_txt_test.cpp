#include "assets/skull_txt.h"

#include <gtest/gtest.h>

#include "support/files.h"
#include "support/mesh_shapes.h"

namespace qs::assets {
namespace {

// A front face seen from a camera at −z (the book's default view): a=(0,0,0), b=(0,1,0), c=(1,0,0)
// is clockwise on that screen, which is D3D's front, with the outward normal (0,0,−1) towards the camera.
// Written with CRLF, tabs, 3-digit exponents and trailing whitespace, like files from Windows tools.
const char* kTriangle =
    "VertexCount: 3\r\n"
    "TriangleCount: 1\r\n"
    "VertexList (pos, normal)\r\n"
    "{\r\n"
    "\t0 0 0 0 0 -1   \r\n"
    "\t0 1.0e+000 0 0 0 -1\t\r\n"
    "\t1 0 2.5e-005 0 0 -1\r\n"
    "}\r\n"
    "TriangleList\r\n"
    "{\r\n"
    "\t0 1 2 \r\n"
    "}\r\n";

TEST(SkullTxt, ParsesToleratingWindowsText) {
  const Mesh m = parse_skull_txt(kTriangle, "tri.txt");
  ASSERT_EQ(m.positions.size(), 3u);
  EXPECT_EQ(m.positions[1], glm::vec3(0, 1, 0));
  EXPECT_FLOAT_EQ(m.positions[2].z, 2.5e-5f);
  EXPECT_EQ(m.normals[0], glm::vec3(0, 0, -1));
  EXPECT_EQ(m.indices, (std::vector<std::uint32_t>{0, 1, 2}));
  EXPECT_EQ(m.uvs.size(), 3u);  // spherical UVs, the file has none
  EXPECT_EQ(m.bounds.max, glm::vec3(1, 1, 2.5e-5f));
}

TEST(SkullTxt, D3DFrontFaceSatisfiesOurWindingRule) {
  // mesh.h: cross(b − a, c − a) points along the outward normal.
  EXPECT_DOUBLE_EQ(test::outward_fraction(parse_skull_txt(kTriangle, "tri.txt")), 1.0);
}

TEST(SkullTxt, RoundTripKeepsGeometryExactly) {
  test::ScratchDir dir("skull_rt");
  Mesh in = test::icosphere(3, glm::vec3(0.1f, -2.7f, 3.3f), 1.7f);
  const auto path = dir.path() / "sphere.txt";
  write_skull_txt(path, in);
  // Only the file itself: the atomic write's temporary is gone.
  EXPECT_EQ(dir.entry_count(), 1u);
  const std::string text = test::read_file(path);
  EXPECT_EQ(text.rfind("VertexCount: 642\nTriangleCount: 1280\nVertexList (pos, normal)\n{\n", 0), 0u);
  const Mesh out = load_skull_txt(path);
  EXPECT_EQ(out.positions, in.positions);
  EXPECT_EQ(out.indices, in.indices);
  ASSERT_EQ(out.normals.size(), in.normals.size());
  for (std::size_t i = 0; i < in.normals.size(); ++i)
    EXPECT_NEAR(glm::distance(out.normals[i], in.normals[i]), 0, 1e-6f);
  EXPECT_DOUBLE_EQ(test::outward_fraction(out), 1.0);
}

TEST(SkullTxt, WriteReplacesExistingFileAtomically) {
  test::ScratchDir dir("skull_atomic");
  const auto path = dir.write("m.txt", "old");
  write_skull_txt(path, test::icosphere(0));
  EXPECT_EQ(load_skull_txt(path).positions.size(), 12u);
  EXPECT_THROW(write_skull_txt(dir.path() / "no" / "such" / "dir.txt", test::icosphere(0)),
               std::runtime_error);
}

struct BadCase {
  const char* label;
  std::string text;
  const char* fragment;
};

TEST(SkullTxt, BadFilesGiveClearErrors) {
  const std::string head = "VertexCount: 3\nTriangleCount: 1\nVertexList (pos, normal)\n{\n";
  const std::string verts = "0 0 0 0 0 -1\n0 1 0 0 0 -1\n1 0 0 0 0 -1\n}\n";
  const std::string tris = "TriangleList\n{\n0 1 2\n}\n";
  const BadCase cases[] = {
      {"empty", "", "expected 'VertexCount:'"},
      {"wrong header", "VertexCnt: 3\n", "expected 'VertexCount:'"},
      {"negative count", "VertexCount: -3\nTriangleCount: 1\n", "non-negative integer"},
      {"lying vertex count", "VertexCount: 4000000000\nTriangleCount: 1\nVertexList\n{\n}\n",
       "more than the rest"},
      {"lying triangle count", "VertexCount: 1\nTriangleCount: 99999999999\n{\n0 0 0 0 0 1\n}\n",
       "more than the rest"},
      {"truncated vertices", head + "0 0 0 0 0 -1\n0 1 0 0 0 -1\n1 0 0", "expected a number"},
      {"too few vertices", head + "0 0 0 0 0 -1\n0 1 0 0 0 -1\n}\n" + tris + "\n\n\n\n\n\n",
       "expected a number"},
      {"too many vertices", head + "0 0 0 0 0 -1\n" + verts + tris, "more vertices than"},
      {"truncated triangles", head + verts + "TriangleList\n{\n0 1", "expected a non-negative integer"},
      {"missing close", head + verts + "TriangleList\n{\n0 1 2\n", "expected '}'"},
      {"index out of range", head + verts + "TriangleList\n{\n0 1 3\n}\n", "uses vertex 3"},
      {"garbage number", head + "0 0 zero 0 0 -1\n" + verts.substr(13) + tris, "expected a number"},
      {"nan position", head + "nan 0 0 0 0 -1\n" + verts.substr(13) + tris, "non-finite position"},
      {"inf position", head + "0 inf 0 0 0 -1\n" + verts.substr(13) + tris, "non-finite position"},
      {"no triangles",
       "VertexCount: 3\nTriangleCount: 0\nVertexList (pos, normal)\n{\n" + verts + "TriangleList\n{\n}\n",
       "no triangles"},
      {"trailing junk", head + verts + tris + "extra\n", "unexpected 'extra'"},
  };
  for (const BadCase& c : cases) {
    try {
      parse_skull_txt(c.text, "bad.txt");
      ADD_FAILURE() << c.label << ": no error";
    } catch (const LoadError& e) {
      const std::string what = e.what();
      EXPECT_EQ(what.rfind("bad.txt: ", 0), 0u) << c.label << ": " << what;
      EXPECT_NE(what.find(c.fragment), std::string::npos) << c.label << ": " << what;
    }
  }
}

TEST(SkullTxt, ZeroNormalIsRecomputedWithAWarning) {
  const std::string text =
      "VertexCount: 3\nTriangleCount: 1\nVertexList (pos, normal)\n{\n"
      "0 0 0 0 0 0\n0 1 0 0 0 -1\n1 0 0 0 0 -1\n}\nTriangleList\n{\n0 1 2\n}\n";
  const Mesh m = parse_skull_txt(text, "zero.txt");
  ASSERT_EQ(m.warnings.size(), 1u);
  EXPECT_NE(m.warnings[0].find("zero.txt: 1 of 3 vertex normals are invalid"), std::string::npos);
  // cross(b − a, c − a) of (0,0,0), (0,1,0), (1,0,0) is −z, the way the file's other normals point.
  EXPECT_EQ(m.normals[0], glm::vec3(0, 0, -1));
}

TEST(SkullTxt, MissingFile) {
  try {
    load_skull_txt("/nonexistent/skull.txt");
    ADD_FAILURE();
  } catch (const LoadError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/skull.txt: cannot open file");
  }
}

}  // namespace
}  // namespace qs::assets
