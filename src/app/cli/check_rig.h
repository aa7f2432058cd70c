// `check FILE.glb`'s lines about the node tree and the skin (issue 22), apart from cmd_check.cpp.
#pragma once

#include <string>

#include "assets/gltf_animation.h"

namespace qs::app {

// The scene's node tree (each node with the animations that move it) and the skinned mesh's skin
// (its joints, inverse binds, vertices and how many influences they have), and whether --model plays
// the scene as a node tree (assets::is_node_tree, first animation), two-space indented lines
// ending in '\n'; "" when the file has no skin and no animated node with a parent (a single node's
// animation says it all; the tree is then not read). Throws assets::LoadError for what assets::load_gltf_rig
// refuses.
std::string rig_listing(const std::string& file, const assets::GltfAnimationSummary& summary);

// Whether --animation SELECTION means every animation at once ("all", and no animation has that name).
bool plays_all(const assets::GltfAnimationSummary& summary, const std::string& selection);
// check --animation all's last line: "FILE: ok: all N animations at once, M nodes moved, T0–T1 s\n".
// Throws assets::LoadError for what assets::load_gltf_rig refuses (e.g. two animations on one node).
std::string all_animations_ok(const std::string& file);

}  // namespace qs::app
