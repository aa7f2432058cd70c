// Skeletons (issue 22): the lecture's BoneAnimation once per joint (Luna ch. 23's SkinnedData, glTF's
// node tree), composed down the hierarchy into world matrices, and a skin's palette of world × inverse
// bind matrices. Validated data built once (Skeleton::build, Skin::build), then three jobs over spans
// the caller owns: sample_locals → compose_world → skin_palette. Column vectors (p' = M·p), column-major
// glm matrices; no Vulkan, no file formats here.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <glm/mat4x4.hpp>

#include "anim/clip.h"
#include "anim/keyframe.h"

namespace qs::anim {

// The most joints a skeleton or a skin may have (engines commonly cap at 256 or 1,024).
inline constexpr std::size_t kMaxJoints = 1024;

// Thrown by Skeleton::build and Skin::build; what() names the entry, e.g.
// "joints[3].parent: must be -1 or less than 3 (5)" or "skin.inverse_bind[2]: not invertible".
struct SkeletonError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

struct Joint {
  std::string name;  // as in the file (may be empty)
  int parent = -1;   // the parent joint's index, less than this joint's own; -1: a root
  Pose rest;         // the local pose when no animation moves the joint
};

class Skeleton {
 public:
  Skeleton() = default;  // no joints

  // Valid when: 1..kMaxJoints joints; every parent is -1 or less than the joint's own index (parents
  // precede their children: loaders order the joints so, .m3d files already are); rest poses are
  // finite, translation and scale within ±kMaxMagnitude, scales > 0, rotations non-zero (normalized
  // here). Throws SkeletonError naming the first joint that is not.
  static Skeleton build(std::vector<Joint> joints);

  std::span<const Joint> joints() const { return joints_; }
  std::size_t size() const { return joints_.size(); }
  bool empty() const { return joints_.empty(); }
  // The first joint called `name`, or -1.
  int find(std::string_view name) const;
  // joints()[i].parent for every i, contiguous (what compose_world walks).
  std::span<const int> parents() const { return parents_; }

 private:
  std::vector<Joint> joints_;
  std::vector<int> parents_;
};

// One animation of a whole skeleton: a Clip per joint, as Luna's AnimationClip holds a BoneAnimation
// per bone. An empty Clip leaves its joint at its rest pose; each clip clamps outside its own keys.
struct SkeletalAnimation {
  std::string name;
  std::vector<Clip> joints;  // one per skeleton joint (same order)
  // Earliest first key / latest last key of any non-empty joint clip (0 when all are empty): Luna's
  // clip end is the latest key of any bone.
  float start_time() const;
  float end_time() const;
};

// A skin: which skeleton joints deform a mesh and each one's inverse bind matrix (glTF's
// inverseBindMatrices, Luna's bone offsets in column-vector form).
class Skin {
 public:
  Skin() = default;

  // Valid when: 1..kMaxJoints joints, each an index below skeleton_size; inverse_bind empty (all
  // identity, as glTF allows) or one finite, invertible matrix per joint (|det| > 1e-12). Throws
  // SkeletonError naming the entry ("skin.joints[4]: joint 77 is not in the skeleton (12 joints)").
  static Skin build(std::vector<std::uint32_t> joints, std::vector<glm::mat4> inverse_bind,
                    std::size_t skeleton_size);

  std::span<const std::uint32_t> joints() const { return joints_; }
  std::span<const glm::mat4> inverse_bind() const { return inverse_bind_; }  // one per joint
  std::size_t size() const { return joints_.size(); }
  // Every inverse bind matrix has the bottom row (0, 0, 0, 1) exactly: skin_palette then multiplies
  // 3 columns of 3 instead of 4 of 4 (same result).
  bool affine() const { return affine_; }

 private:
  std::vector<std::uint32_t> joints_;
  std::vector<glm::mat4> inverse_bind_;  // identities filled in when built from an empty list
  bool affine_ = true;
};

// The jobs. Every span is sized as stated; they throw nothing and allocate nothing.
// locals[i] = animation.joints[i] sampled at t (Clip::sample: clamped outside the joint's keys), or
// joints[i].rest for an empty clip or a joint past animation.joints.size(). locals: size().
void sample_locals(const Skeleton& skeleton, const SkeletalAnimation& animation, float t,
                   std::span<Pose> locals);
// The same with a cursor per joint (anim::Sampler's): amortized O(1) per track for forward playback.
// cursors: size(), zero-initialised before the first call, kept by the caller between calls.
void sample_locals(const Skeleton& skeleton, const SkeletalAnimation& animation, float t,
                   std::span<Pose> locals, std::span<std::array<std::size_t, 3>> cursors);
// world[i] = world[parent(i)] · world_matrix(locals[i]); a root's is `root` · world_matrix(locals[i]).
// locals, world: size().
void compose_world(const Skeleton& skeleton, std::span<const Pose> locals, std::span<glm::mat4> world,
                   const glm::mat4& root = glm::mat4(1.0f));
// palette[k] = world[skin.joints()[k]] · skin.inverse_bind()[k] (glTF's joint matrix; Luna's final
// transform offset·toRoot, transposed to column vectors). world: the skeleton's; palette: skin.size().
void skin_palette(const Skin& skin, std::span<const glm::mat4> world, std::span<glm::mat4> palette);

}  // namespace qs::anim
