// `pose` on a glTF node inside a node tree (issue 22): the node's world matrix is its ancestors' world
// × its own local matrix, each ancestor moved by the selected animation (or, with --animation all, by
// every animation at once, as Blender writes one per object). Apart from cmd_pose.cpp so that the
// skeleton's own `pose` options stay in theirs.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>

#include "anim/compare.h"
#include "anim/keyframe.h"

namespace qs::app {

// One printed pose: time, the node's local pose, its world matrix and (pose --method) the angular speed.
using PoseLine = std::function<std::string(float, const anim::Pose&, const glm::mat4&, const float*)>;

struct TreePoseRequest {
  std::string file, animation, node;
  std::optional<anim::Method> method;
  std::vector<double> times;
};

// The exit code when the tree path answered (lines on stdout, problems on stderr), or nullopt when the
// plain single-node path applies unchanged: the selection is not "all" and the node has no parent in
// the scene, or the plain importer refuses the selection (it then prints its own error).
std::optional<int> pose_in_tree(const TreePoseRequest& request, const PoseLine& line);

}  // namespace qs::app
