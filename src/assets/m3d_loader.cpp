// .m3d: the header, materials, subset table, vertices and triangles, and the model put together
// (m3d_skeleton.cpp reads the bones and clips). The rules are m3d_loader.h's.
#include "assets/m3d_loader.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "assets/m3d_tokens.h"
#include "assets/mesh_utils.h"
#include "assets/model_file.h"
#include "base/format_number.h"

namespace qs::assets {
namespace {

using m3d::Tokens;

// The least text a material, a subset line, a vertex (static / skinned) and a triangle can be: the
// labels and one-digit values. A count beyond remaining / this is a lie.
constexpr std::size_t kMinMaterialBytes = 100;
constexpr std::size_t kMinSubsetBytes = 60;
constexpr std::size_t kMinStaticVertexBytes = 60;
constexpr std::size_t kMinSkinnedVertexBytes = 100;
constexpr std::size_t kMinTriangleBytes = 6;
constexpr std::size_t kMinBoneBytes = 66;  // its BoneOffset and ParentIndexOfBone lines

struct Header {
  std::uint64_t materials = 0, vertices = 0, triangles = 0, bones = 0, clips = 0;
};

// Each count is checked as soon as it is read (so a refusal names its line) against the whole rest
// of the file; each section checks again against what is left when it starts.
Header read_header(Tokens& tok) {
  tok.section("m3d-File-Header");
  Header h;
  const auto read = [&](const char* label, std::size_t min_bytes) {
    tok.expect(label, "in the header");
    const std::uint64_t n = tok.count(label);
    tok.check_fits(n, min_bytes, label);
    return n;
  };
  h.materials = read("#Materials", kMinMaterialBytes + kMinSubsetBytes);
  h.vertices = read("#Vertices", kMinStaticVertexBytes);
  h.triangles = read("#Triangles", kMinTriangleBytes);
  tok.expect("#Bones", "in the header");
  h.bones = tok.count("#Bones");
  if (h.bones > anim::kMaxJoints)
    tok.fail("#Bones " + std::to_string(h.bones) + ": at most " + std::to_string(anim::kMaxJoints) +
             " bones are supported");
  tok.check_fits(h.bones, kMinBoneBytes, "#Bones");
  tok.expect("#AnimationClips", "in the header");
  h.clips = tok.count("#AnimationClips");
  if (h.clips > kMaxM3dClips)
    tok.fail("#AnimationClips " + std::to_string(h.clips) + ": at most " + std::to_string(kMaxM3dClips) +
             " clips are supported");
  if (h.bones == 0 && h.clips > 0)
    tok.fail("#AnimationClips " + std::to_string(h.clips) + " with #Bones 0: clips animate bones");
  if (h.vertices > 0xFFFFFFFFull) tok.fail("#Vertices: too many for 32-bit indices");
  return h;
}

std::string word(Tokens& tok, const char* label, const std::string& where) {
  tok.expect(label, where);
  const std::string_view t = tok.next();
  if (t.empty()) tok.fail(std::string("expected a value after '") + label + "' " + where);
  return std::string(t);
}

glm::vec3 vec3(Tokens& tok, const char* label, const std::string& where) {
  tok.expect(label, where);
  glm::vec3 v;
  for (int i = 0; i < 3; ++i) v[i] = tok.number(std::string(label) + " " + where);
  return v;
}

M3dMaterial read_material(Tokens& tok, std::uint64_t i) {
  const std::string where = "(material " + std::to_string(i) + ")";
  M3dMaterial m;
  m.name = word(tok, "Name:", where);
  m.diffuse = vec3(tok, "Diffuse:", where);
  m.fresnel0 = vec3(tok, "Fresnel0:", where);
  tok.expect("Roughness:", where);
  m.roughness = tok.number("Roughness " + where);
  tok.expect("AlphaClip:", where);
  const std::int64_t clip = tok.integer("AlphaClip " + where);
  if (clip != 0 && clip != 1) tok.fail("AlphaClip " + std::to_string(clip) + ": expected 0 or 1");
  m.alpha_clip = clip == 1;
  m.type_name = word(tok, "MaterialTypeName:", where);
  m.diffuse_map = word(tok, "DiffuseMap:", where);
  m.normal_map = word(tok, "NormalMap:", where);
  return m;
}

std::uint32_t field(Tokens& tok, const char* label, const std::string& where) {
  tok.expect(label, where);
  const std::uint64_t v = tok.count(std::string(label) + " " + where);
  if (v > 0xFFFFFFFFull) tok.fail(std::string(label) + " " + std::to_string(v) + ": too large");
  return static_cast<std::uint32_t>(v);
}

M3dSubset read_subset(Tokens& tok, std::uint64_t i, const Header& h) {
  const std::string where = "(subset " + std::to_string(i) + ")";
  M3dSubset s;
  s.id = field(tok, "SubsetID:", where);
  s.vertex_start = field(tok, "VertexStart:", where);
  s.vertex_count = field(tok, "VertexCount:", where);
  s.face_start = field(tok, "FaceStart:", where);
  s.face_count = field(tok, "FaceCount:", where);
  if (std::uint64_t(s.vertex_start) + s.vertex_count > h.vertices)
    tok.fail("subset " + std::to_string(i) + ": vertices " + std::to_string(s.vertex_start) + " + " +
             std::to_string(s.vertex_count) + " go past #Vertices " + std::to_string(h.vertices));
  if (std::uint64_t(s.face_start) + s.face_count > h.triangles)
    tok.fail("subset " + std::to_string(i) + ": faces " + std::to_string(s.face_start) + " + " +
             std::to_string(s.face_count) + " go past #Triangles " + std::to_string(h.triangles));
  return s;
}

// BlendWeights and BlendIndices of vertex v: w3 = 1 − w0 − w1 − w2 (the file's fourth is read, unused).
void read_influence(Tokens& tok, std::uint64_t v, std::size_t bones, Influences& inf) {
  const std::string where = "(vertex " + std::to_string(v) + ")";
  tok.expect("BlendWeights:", where);
  glm::vec4 w;
  for (int i = 0; i < 4; ++i) w[i] = tok.number("BlendWeights " + where);
  for (int i = 0; i < 3; ++i)
    if (!(w[i] >= 0.0f))
      tok.fail("BlendWeights " + where + ": weight " + base::shortest(w[i]) + " is negative; expected 0..1");
  const float sum = w[0] + w[1] + w[2];
  if (sum > 1.0f + 1e-3f)
    tok.fail("BlendWeights " + where + ": w0 + w1 + w2 = " + base::shortest(sum) +
             " exceeds 1 (the fourth weight is 1 − w0 − w1 − w2)");
  w[3] = std::max(0.0f, 1.0f - sum);
  w /= w[0] + w[1] + w[2] + w[3];  // 1 up to rounding; exactly renormalised when the sum crept over 1
  tok.expect("BlendIndices:", where);
  std::array<std::uint16_t, 4> j{};
  for (int i = 0; i < 4; ++i) {
    const std::uint64_t k = tok.count("BlendIndices " + where);
    if (k >= bones && w[i] > 0.0f)
      tok.fail("BlendIndices " + where + ": bone " + std::to_string(k) + " has weight but #Bones is " +
               std::to_string(bones));
    j[i] = k < bones ? static_cast<std::uint16_t>(k) : 0;  // an unweighted slot's index is unused
  }
  inf.joints.push_back(j);
  inf.weights.push_back(w);
}

void read_vertices(Tokens& tok, const Header& h, SkinnedModel& model) {
  tok.section("Vertices");
  const bool skinned = h.bones > 0;
  tok.check_fits(h.vertices, skinned ? kMinSkinnedVertexBytes : kMinStaticVertexBytes, "#Vertices");
  Mesh& mesh = model.mesh;
  mesh.positions.reserve(h.vertices);
  mesh.normals.reserve(h.vertices);
  mesh.uvs.reserve(h.vertices);
  if (skinned) {
    model.influences.joints.reserve(h.vertices);
    model.influences.weights.reserve(h.vertices);
  }
  for (std::uint64_t v = 0; v < h.vertices; ++v) {
    const std::string where = "(vertex " + std::to_string(v) + ")";
    mesh.positions.push_back(vec3(tok, "Position:", where));
    tok.expect("Tangent:", where);
    for (int i = 0; i < 4; ++i) tok.number("Tangent " + where);  // not kept: Mesh has no tangents
    mesh.normals.push_back(vec3(tok, "Normal:", where));
    tok.expect("Tex-Coords:", where);
    const float u = tok.number("Tex-Coords " + where);
    mesh.uvs.emplace_back(u, tok.number("Tex-Coords " + where));
    if (skinned) read_influence(tok, v, h.bones, model.influences);
  }
}

void read_triangles(Tokens& tok, const Header& h, Mesh& mesh) {
  tok.section("Triangles");
  tok.check_fits(h.triangles, kMinTriangleBytes, "#Triangles");
  mesh.indices.reserve(h.triangles * 3);
  for (std::uint64_t t = 0; t < h.triangles; ++t)
    for (int c = 0; c < 3; ++c) {
      const std::uint64_t k = tok.count("triangle " + std::to_string(t));
      if (k >= h.vertices)
        tok.fail("triangle " + std::to_string(t) + " uses vertex " + std::to_string(k) +
                 " but #Vertices is " + std::to_string(h.vertices));
      mesh.indices.push_back(static_cast<std::uint32_t>(k));  // file order: see m3d_loader.h
    }
}

// The skeleton (bones named Bone0.., rest = identity), the skin (every bone, offsets as inverse binds).
void build_skeleton(const m3d::Bones& bones, SkinnedModel& model) {
  std::vector<anim::Joint> joints(bones.parents.size());
  for (std::size_t k = 0; k < joints.size(); ++k)
    joints[k] = {"Bone" + std::to_string(k), bones.parents[k], {}};
  std::vector<std::uint32_t> skin_joints(joints.size());
  std::iota(skin_joints.begin(), skin_joints.end(), 0u);
  model.skeleton = anim::Skeleton::build(std::move(joints));
  model.skin = anim::Skin::build(std::move(skin_joints), bones.offsets, model.skeleton.size());
}

}  // namespace

M3dFile parse_m3d(std::string_view text, const std::string& name) {
  Tokens tok(text, name);
  const Header h = read_header(tok);
  M3dFile f;
  tok.section("Materials");
  tok.check_fits(h.materials, kMinMaterialBytes, "#Materials");
  for (std::uint64_t i = 0; i < h.materials; ++i) f.materials.push_back(read_material(tok, i));
  tok.section("SubsetTable");
  tok.check_fits(h.materials, kMinSubsetBytes, "#Materials (one subset each)");
  for (std::uint64_t i = 0; i < h.materials; ++i) f.subsets.push_back(read_subset(tok, i, h));
  read_vertices(tok, h, f.model);
  read_triangles(tok, h, f.model.mesh);
  if (h.bones > 0 || !tok.peek().empty()) {  // a static file may stop after its triangles
    const m3d::Bones bones = m3d::read_bones(tok, h.bones);
    try {
      if (h.bones > 0) build_skeleton(bones, f.model);
    } catch (const anim::SkeletonError& e) {
      throw LoadError(name + ": " + e.what());  // read_bones checked what build does: not expected
    }
    if (h.clips > 0 || !tok.peek().empty()) f.model.animations = m3d::read_clips(tok, h.clips, h.bones);
  }
  if (const std::string_view rest = tok.next(); !rest.empty())
    tok.fail("unexpected " + Tokens::describe(rest) + " after the last section");
  finalize_mesh(name, f.model.mesh);
  f.model.warnings = f.model.mesh.warnings;
  f.model.book_placement = true;
  return f;
}

M3dFile load_m3d(const std::filesystem::path& path) {
  const std::string name = path.string();
  return parse_m3d(read_model_file(path, name), name);
}

}  // namespace qs::assets
