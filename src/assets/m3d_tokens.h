// The .m3d reader's shared declarations (m3d_loader.cpp, m3d_skeleton.cpp): its tokenizer is the text
// formats' TextTokens; the sections after the triangles are read by m3d_skeleton.cpp.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/mat4x4.hpp>

#include "anim/skeleton.h"
#include "assets/text_tokens.h"

namespace qs::assets::m3d {

using Tokens = TextTokens;

// The sections after the triangles (m3d_skeleton.cpp), shared with m3d_loader.cpp.
struct Bones {
  std::vector<glm::mat4> offsets;  // column-vector inverse binds (the file's rows as columns)
  std::vector<int> parents;
};
// BoneOffsets and BoneHierarchy for `count` bones (count ≤ anim::kMaxJoints, checked by the caller).
Bones read_bones(Tokens& tok, std::size_t count);
// AnimationClips: `clips` clips (≤ kMaxM3dClips) of one clip per bone each.
std::vector<anim::SkeletalAnimation> read_clips(Tokens& tok, std::uint64_t clips, std::size_t bones);

}  // namespace qs::assets::m3d
