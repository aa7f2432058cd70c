// The one nesting limit of every JSON reader: io/json.h (keyframes files) and assets/gltf_scan.h (a
// glTF's JSON, checked before tinygltf's recursive parser sees it). Arrays and objects nested deeper are
// an error, so hostile input such as 100000 '[' never recurses deep; real files nest fewer than 10.
#pragma once

namespace qs::base {

inline constexpr int kMaxJsonDepth = 64;

}  // namespace qs::base
