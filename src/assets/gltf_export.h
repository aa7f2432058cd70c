// glTF 2.0 export: one GLB with a mesh, its material and one animation — the clip's three tracks as
// three channels in their own interpolation, in glTF's axes — readable by any glTF viewer and, through
// load_gltf and load_gltf_animation, back into quatskull unchanged.
#pragma once

#include <filesystem>
#include <string>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "anim/clip.h"
#include "assets/mesh.h"

namespace qs::assets {

// A metallic-roughness material; fresnel_r0 (the book's specular term) is kept in the material's extras.
struct ExportMaterial {
  std::string name = "skull";
  glm::vec4 base_color{1.0f};
  float metallic = 0.0f;
  float roughness = 0.5f;
  glm::vec3 fresnel_r0{0.04f};
};

struct ExportNames {
  std::string node = "skull";
  std::string animation = "skull";
  std::string generator = "quatskull";
};

// The file's layout: scene 0 holds node 0 (`names.node`, the animated node: its three channels give its
// translation, rotation and scale in glTF axes, i.e. M·W·M with M = diag(1, 1, −1) for the clip's world
// matrix W) with one child, node 1, which holds the mesh as quatskull draws it (book axes) under the
// scale (1, 1, −1). A viewer thus shows M·W·p for each vertex p — the book's scene in glTF axes — and
// node 0's own (rest) scale is (1, 1, −1) too, so that load_gltf, which bakes the rest transforms of a
// scene into one mesh, gets the mesh back exactly. Tracks: all-STEP / all-LINEAR / all-CUBICSPLINE keep
// their interpolation; STEP and LINEAR mixed are written as LINEAR with the held value repeated one float
// step before the next key; a keyframe clip's translation and scale with "cubic" keys (Catmull-Rom, as
// CUBICSPLINE with its tangents) and linear ones as CUBICSPLINE, a linear segment with its slope as both
// tangents (the same line); an empty track as one key of its identity value. A SQUAD rotation segment
// (keyframes "cubic") has no glTF form: it is written as LINEAR keys sampled from SQUAD, the keys themselves
// plus as many samples between them (up to 255 per segment) as keep slerp between samples within 5e-4 rad of
// SQUAD. The loop flag and a keyframe clip's key list go in the animation's extras (see gltf_anim_data.h),
// which is what makes re-import exact (also of SQUAD). Throws std::invalid_argument for an empty clip or
// mesh, or a track that mixes CUBICSPLINE with other interpolations otherwise (e.g. "cubic" and
// "step" keys).
std::string export_glb_bytes(const Mesh& mesh, const ExportMaterial& material, const anim::Clip& clip,
                             const ExportNames& names = {});

// Writes export_glb_bytes(...) atomically (base::write_file_atomically): a failed write leaves `path` as
// it was. Throws std::runtime_error("PATH: what failed").
void export_glb(const std::filesystem::path& path, const Mesh& mesh, const ExportMaterial& material,
                const anim::Clip& clip, const ExportNames& names = {});

}  // namespace qs::assets
