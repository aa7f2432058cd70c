// Luna's .m3d text format (DX12 book ch. 23, the SkinnedMesh demo's soldier; written from the format's
// description, see docs/skinning.md): header counts, materials, a subset table, vertices (with
// BlendWeights / BlendIndices in a skinned file), triangles, bone offsets, the bone hierarchy and
// animation clips with per-bone keyframes. A file with #Bones 0 is a static model (no blend lines; the
// bone and clip sections may be left out).
//
// Conventions, the book's exactly: positions, normals and winding as in the file (the book's axes, no
// conversion: see skull_txt.h for why D3D's clockwise front already meets mesh.h's rule); UVs as in
// the file (D3D's top-left origin is ours). Bone 0 is the root and every other bone's parent precedes
// it; a bone's local pose is its clip sampled with clamping outside its keys (lerp for translation and
// scale, shortest-arc slerp for the rotation, then scale · rotate · translate); bones without keys stay
// at the identity. BoneOffsetK is read row by row in the book's row-vector form (p' = p·M) and kept
// transposed, i.e. as the column-vector inverse bind matrix: the palette world · offset is the book's
// final transform offset · toRoot in column terms. The fourth blend weight is 1 − w0 − w1 − w2, as the
// book's vertex shader computes it (the file's fourth number is read and not used).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>

#include "assets/skinned_model.h"

namespace qs::assets {

struct M3dMaterial {
  std::string name;
  glm::vec3 diffuse{1.0f}, fresnel0{0.0f};
  float roughness = 0.0f;
  bool alpha_clip = false;
  std::string type_name, diffuse_map, normal_map;  // texture file names as written (the user's files)
};

struct M3dSubset {
  std::uint32_t id = 0, vertex_start = 0, vertex_count = 0, face_start = 0, face_count = 0;
};

struct M3dFile {
  SkinnedModel model;  // a static file: no influences, an empty skeleton and skin, no animations
  std::vector<M3dMaterial> materials;
  std::vector<M3dSubset> subsets;
  bool skinned() const { return !model.skeleton.empty(); }
};

// The most animation clips one file may hold (the book's soldier has one).
inline constexpr std::uint64_t kMaxM3dClips = 256;

// Reads an .m3d file. Refused with LoadError("FILE: line N: what is wrong; what was expected"): a
// missing or misspelt label or section line, counts more than the rest of the file can hold (checked
// before allocating), more than anim::kMaxJoints bones or kMaxM3dClips clips, non-finite numbers,
// negative blend weights or w0 + w1 + w2 > 1, blend indices outside the bones, triangle indices
// outside the vertices, subsets outside the vertices or triangles, bone 0 with a parent other than −1,
// any other bone's parent not in 0..K−1, a non-invertible bone offset, keyframe times not increasing,
// zero rotations or non-positive scales, and anything after the last section.
M3dFile load_m3d(const std::filesystem::path& path);
// Same, from text in memory; `name` is used in messages.
M3dFile parse_m3d(std::string_view text, const std::string& name);

}  // namespace qs::assets
