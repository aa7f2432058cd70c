// A skinned model as every skeleton loader produces it (issue 22: glTF skins, Luna's .m3d): the bind-pose
// mesh, four influences per vertex, the skeleton, its skin and its animations. No Vulkan here.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec4.hpp>

#include "anim/skeleton.h"
#include "assets/mesh.h"

namespace qs::assets {

// Up to four influences per vertex: joints index the skin's joint list (anim::Skin::joints(), not the
// skeleton), weights are ≥ 0 and sum to 1 (loaders renormalise; unused slots have weight 0, joint 0).
struct Influences {
  std::vector<std::array<std::uint16_t, 4>> joints;  // one per vertex
  std::vector<glm::vec4> weights;                    // one per vertex
};

struct SkinnedModel {
  Mesh mesh;              // the bind pose, in the file's axes converted as Mesh says (glTF z negated)
  Influences influences;  // same count as mesh.positions
  anim::Skeleton skeleton;
  anim::Skin skin;
  std::vector<anim::SkeletalAnimation> animations;  // each with one clip per skeleton joint
  std::vector<std::string> warnings;  // "FILE: what was repaired or dropped", for the caller to print
  // An .m3d: placed in a scene as Luna's SkinnedMesh demo places its soldier, with a reflection
  // (app::book_placement); glTF models are already in the scene's axes.
  bool book_placement = false;
};

}  // namespace qs::assets
