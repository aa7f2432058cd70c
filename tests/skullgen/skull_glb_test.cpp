// Checks the committed procedural skull (assets/models/skull.glb) independently of the generator:
// it is read back with tinygltf, and every property is measured here from the raw arrays.
#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>
#include <numeric>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "support/files.h"

namespace {

struct Loaded {
  tinygltf::Model model;
  std::string error;  // why the file could not be read; empty when it could
  std::vector<glm::vec3> pos, nrm;
  std::vector<std::uint32_t> idx;
};

template <typename T>
std::vector<T> accessor_data(const tinygltf::Model& m, int accessor, int components) {
  const tinygltf::Accessor& a = m.accessors.at(accessor);
  const tinygltf::BufferView& v = m.bufferViews.at(a.bufferView);
  const tinygltf::Buffer& b = m.buffers.at(v.buffer);
  const std::size_t stride = v.byteStride ? v.byteStride : sizeof(T) * components;
  std::vector<T> out(a.count * components);
  for (std::size_t i = 0; i < a.count; ++i)
    std::memcpy(&out[i * components], &b.data.at(v.byteOffset + a.byteOffset + i * stride),
                sizeof(T) * components);
  return out;
}

// Reads the committed file once for all tests. Checks nothing: what it finds is the tests' business.
const Loaded& skull() {
  static const Loaded loaded = [] {
    Loaded l;
    tinygltf::TinyGLTF loader;
    std::string warn;
    if (!loader.LoadBinaryFromFile(&l.model, &l.error, &warn, QS_SKULL_GLB)) {
      if (l.error.empty()) l.error = "tinygltf failed without a message";
      return l;
    }
    try {
      const tinygltf::Primitive& prim = l.model.meshes.at(0).primitives.at(0);
      const auto p = accessor_data<float>(l.model, prim.attributes.at("POSITION"), 3);
      const auto n = accessor_data<float>(l.model, prim.attributes.at("NORMAL"), 3);
      for (std::size_t i = 0; i + 2 < p.size(); i += 3) l.pos.emplace_back(p[i], p[i + 1], p[i + 2]);
      for (std::size_t i = 0; i + 2 < n.size(); i += 3) l.nrm.emplace_back(n[i], n[i + 1], n[i + 2]);
      l.idx = accessor_data<std::uint32_t>(l.model, prim.indices, 1);
    } catch (const std::out_of_range& e) {
      l.error = std::string("no mesh, POSITION, NORMAL or indices where expected (") + e.what() + ")";
    }
    return l;
  }();
  return loaded;
}

// Every test reads the committed skull; a file that cannot be read fails each of them here.
class SkullGlb : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_EQ(skull().error, "") << QS_SKULL_GLB; }
};

glm::vec3 lo_of(const std::vector<glm::vec3>& v) {
  glm::vec3 lo(1e30f);
  for (const auto& p : v) lo = glm::min(lo, p);
  return lo;
}
glm::vec3 hi_of(const std::vector<glm::vec3>& v) {
  glm::vec3 hi(-1e30f);
  for (const auto& p : v) hi = glm::max(hi, p);
  return hi;
}

// Per-vertex piece id (union-find over triangles).
std::vector<std::uint32_t> pieces(const Loaded& s) {
  std::vector<std::uint32_t> parent(s.pos.size());
  std::iota(parent.begin(), parent.end(), 0u);
  auto find = [&](std::uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (std::size_t t = 0; t + 2 < s.idx.size(); t += 3)
    for (int c = 1; c < 3; ++c) parent[find(s.idx[t + c])] = find(s.idx[t]);
  std::vector<std::uint32_t> id(s.pos.size());
  for (std::uint32_t v = 0; v < id.size(); ++v) id[v] = find(v);
  return id;
}

// Ray-parity point-in-mesh test (ray along an odd direction so it misses edges and vertices).
bool inside(const Loaded& s, glm::vec3 o) {
  const glm::vec3 d = glm::normalize(glm::vec3(1.0f, 0.1234f, 0.0571f));
  int hits = 0;
  for (std::size_t t = 0; t + 2 < s.idx.size(); t += 3) {
    const glm::vec3 a = s.pos[s.idx[t]], b = s.pos[s.idx[t + 1]], c = s.pos[s.idx[t + 2]];
    const glm::vec3 e1 = b - a, e2 = c - a, pv = glm::cross(d, e2);
    const float det = glm::dot(e1, pv);
    if (std::abs(det) < 1e-12f) continue;
    const glm::vec3 tv = o - a;
    const float u = glm::dot(tv, pv) / det;
    if (u < 0 || u > 1) continue;
    const glm::vec3 qv = glm::cross(tv, e1);
    const float v = glm::dot(d, qv) / det;
    if (v < 0 || u + v > 1) continue;
    if (glm::dot(e2, qv) / det > 0) ++hits;
  }
  return hits % 2 == 1;
}

TEST_F(SkullGlb, RegeneratesByteIdentical) {
  const qs::test::ScratchDir dir("skullgen");
  const std::filesystem::path fresh = dir.path() / "skull.glb";
  const std::string cmd = std::string("\"") + QS_SKULLGEN_EXE + "\" \"" + fresh.string() + "\"";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const std::string fresh_bytes = qs::test::read_file(fresh), committed = qs::test::read_file(QS_SKULL_GLB);
  ASSERT_FALSE(committed.empty()) << QS_SKULL_GLB;
  EXPECT_EQ(fresh_bytes.size(), committed.size());
  EXPECT_TRUE(fresh_bytes == committed) << "assets/models/skull.glb is stale: rebuild target regen_skull";
}

TEST_F(SkullGlb, IsOneTrianglePrimitiveOfFloatsAndUint32Indices) {
  const tinygltf::Model& model = skull().model;
  ASSERT_EQ(model.meshes.size(), 1u);
  ASSERT_EQ(model.meshes[0].primitives.size(), 1u);
  const tinygltf::Primitive& prim = model.meshes[0].primitives[0];
  EXPECT_EQ(prim.mode, TINYGLTF_MODE_TRIANGLES);
  EXPECT_EQ(model.accessors.at(prim.attributes.at("POSITION")).componentType, TINYGLTF_COMPONENT_TYPE_FLOAT);
  EXPECT_EQ(model.accessors.at(prim.attributes.at("NORMAL")).componentType, TINYGLTF_COMPONENT_TYPE_FLOAT);
  EXPECT_EQ(model.accessors.at(prim.indices).componentType, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT);
}

TEST_F(SkullGlb, HasPositionsNormalsIndicesOnly) {
  const Loaded& s = skull();
  const tinygltf::Primitive& prim = s.model.meshes[0].primitives[0];
  std::vector<std::string> attributes;
  for (const auto& [name, id] : prim.attributes) attributes.push_back(name);
  EXPECT_EQ(attributes, (std::vector<std::string>{"NORMAL", "POSITION"}));
  EXPECT_EQ(s.nrm.size(), s.pos.size());
  EXPECT_EQ(s.idx.size() % 3, 0u);
  for (std::uint32_t i : s.idx) ASSERT_LT(i, s.pos.size());
  // The accessor's bounds are the positions' bounds.
  const tinygltf::Accessor& pa = s.model.accessors.at(prim.attributes.at("POSITION"));
  ASSERT_EQ(pa.minValues.size(), 3u);
  ASSERT_EQ(pa.maxValues.size(), 3u);
  EXPECT_EQ(glm::vec3(pa.minValues[0], pa.minValues[1], pa.minValues[2]), lo_of(s.pos));
  EXPECT_EQ(glm::vec3(pa.maxValues[0], pa.maxValues[1], pa.maxValues[2]), hi_of(s.pos));
}

TEST_F(SkullGlb, MatchesTheBooksSizeAndCounts) {
  const Loaded& s = skull();
  const glm::vec3 lo = lo_of(s.pos), hi = hi_of(s.pos), ext = hi - lo;
  EXPECT_NEAR(ext.x, 6.2f, 0.3f);
  EXPECT_NEAR(ext.y, 6.9f, 0.3f);
  EXPECT_NEAR(ext.z, 9.0f, 0.4f);
  EXPECT_NEAR(lo.y, 0.0f, 0.2f);          // the base sits on y = 0
  EXPECT_NEAR(lo.x + hi.x, 0.0f, 0.05f);  // centred left/right
  EXPECT_NEAR(lo.z + hi.z, 0.0f, 0.5f);   // roughly centred front/back
  EXPECT_GE(s.pos.size(), 25000u);
  EXPECT_LE(s.pos.size(), 40000u);
  EXPECT_GE(s.idx.size() / 3, 50000u);
  EXPECT_LE(s.idx.size() / 3, 70000u);
}

TEST_F(SkullGlb, EveryEdgeHasExactlyTwoOppositeTriangles) {
  const Loaded& s = skull();
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
  for (std::size_t t = 0; t + 2 < s.idx.size(); t += 3)
    for (int c = 0; c < 3; ++c) ++directed[{s.idx[t + c], s.idx[t + (c + 1) % 3]}];
  std::size_t bad = 0;
  for (const auto& [e, count] : directed) {
    const auto back = directed.find({e.second, e.first});
    if (count != 1 || back == directed.end() || back->second != 1) ++bad;
  }
  EXPECT_EQ(bad, 0u) << "edges not shared by exactly two consistently wound triangles";
}

TEST_F(SkullGlb, IsTwoClosedPartsWithPositiveVolume) {
  const Loaded& s = skull();
  const auto id = pieces(s);
  std::map<std::uint32_t, double> volume;  // signed volume per piece (divergence theorem)
  for (std::size_t t = 0; t + 2 < s.idx.size(); t += 3) {
    const glm::vec3 a = s.pos[s.idx[t]], b = s.pos[s.idx[t + 1]], c = s.pos[s.idx[t + 2]];
    volume[id[s.idx[t]]] += glm::dot(a, glm::cross(b, c)) / 6.0;
  }
  ASSERT_EQ(volume.size(), 2u) << "expected cranium and mandible";
  for (const auto& [piece, v] : volume) EXPECT_GT(v, 1.0) << "piece " << piece << " is inside out";
}

TEST_F(SkullGlb, NoDegenerateTrianglesAndWeldedVertices) {
  const Loaded& s = skull();
  std::size_t degenerate = 0;
  for (std::size_t t = 0; t + 2 < s.idx.size(); t += 3) {
    const glm::vec3 a = s.pos[s.idx[t]], b = s.pos[s.idx[t + 1]], c = s.pos[s.idx[t + 2]];
    if (s.idx[t] == s.idx[t + 1] || s.idx[t + 1] == s.idx[t + 2] || s.idx[t] == s.idx[t + 2] ||
        glm::length(glm::cross(b - a, c - a)) < 1e-7f)
      ++degenerate;
  }
  EXPECT_EQ(degenerate, 0u);
  std::vector<std::uint32_t> order(s.pos.size());
  std::iota(order.begin(), order.end(), 0u);
  auto key = [&](std::uint32_t i) { return std::make_tuple(s.pos[i].x, s.pos[i].y, s.pos[i].z); };
  std::sort(order.begin(), order.end(), [&](auto a, auto b) { return key(a) < key(b); });
  std::size_t duplicates = 0;
  for (std::size_t i = 1; i < order.size(); ++i) duplicates += key(order[i]) == key(order[i - 1]);
  EXPECT_EQ(duplicates, 0u) << "vertices at the same position are not welded";
}

TEST_F(SkullGlb, NormalsAreUnitAndAgreeWithWinding) {
  const Loaded& s = skull();
  std::size_t not_unit = 0, disagree = 0;
  for (const auto& n : s.nrm) not_unit += std::abs(glm::length(n) - 1.0f) > 1e-4f;
  for (std::size_t t = 0; t + 2 < s.idx.size(); t += 3) {
    const glm::vec3 a = s.pos[s.idx[t]], b = s.pos[s.idx[t + 1]], c = s.pos[s.idx[t + 2]];
    const glm::vec3 face = glm::cross(b - a, c - a);
    const glm::vec3 sum = s.nrm[s.idx[t]] + s.nrm[s.idx[t + 1]] + s.nrm[s.idx[t + 2]];
    disagree += glm::dot(face, sum) <= 0.0f;
  }
  EXPECT_EQ(not_unit, 0u);
  EXPECT_EQ(disagree, 0u) << "triangles whose winding points against their vertex normals";
}

// The indices are in vertex-cache order (skullgen runs meshopt_optimizeVertexCache): simulated here with
// a plain 16-entry FIFO post-transform cache, the marching-cubes scan order misses 1.12 vertices per
// triangle; cache-ordered meshes of this kind land near 0.7.
TEST_F(SkullGlb, IndicesAreInVertexCacheOrder) {
  const Loaded& s = skull();
  constexpr std::size_t kCache = 16;
  std::vector<std::uint32_t> fifo;
  std::size_t misses = 0;
  for (std::uint32_t i : s.idx) {
    if (std::find(fifo.begin(), fifo.end(), i) != fifo.end()) continue;
    ++misses;
    fifo.push_back(i);
    if (fifo.size() > kCache) fifo.erase(fifo.begin());
  }
  ASSERT_FALSE(s.idx.empty());
  const double acmr = static_cast<double>(misses) / static_cast<double>(s.idx.size() / 3);
  EXPECT_LT(acmr, 0.8) << "average cache miss ratio (16-entry FIFO)";
}

// ... and the vertices in the order the indices first use them (meshopt_optimizeVertexFetch).
TEST_F(SkullGlb, VerticesAreInFirstUseOrder) {
  const Loaded& s = skull();
  std::uint32_t next = 0;
  std::size_t out_of_order = 0;
  for (std::uint32_t i : s.idx) {
    if (i == next)
      ++next;
    else if (i > next)
      ++out_of_order;
  }
  EXPECT_EQ(out_of_order, 0u);
  EXPECT_EQ(next, s.pos.size()) << "vertices no triangle uses";
}

// The skull sits pitched 25 degrees face-up about +x like the book's (issue 23): the points below are
// spots of the upright skull (eye-ear line level) turned by that pitch and moved to where the asset
// rests, written out by hand.
TEST_F(SkullGlb, FaceLooksTowardMinusZAndUp) {
  const Loaded& s = skull();
  for (float x : {-1.15f, 1.15f}) {
    EXPECT_FALSE(inside(s, {x, 4.08f, -2.51f})) << "no eye socket at x = " << x;
    EXPECT_TRUE(inside(s, {x, 1.85f, 3.33f})) << "back of the cranium is not solid at x = " << x;
  }
  EXPECT_TRUE(inside(s, {0.0f, 3.49f, 1.0f}));     // braincase
  EXPECT_FALSE(inside(s, {0.0f, 3.15f, -3.24f}));  // nasal aperture
  EXPECT_TRUE(inside(s, {0.0f, 1.34f, -4.08f}));   // chin
}

}  // namespace
