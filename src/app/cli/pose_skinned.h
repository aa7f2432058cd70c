// `quatskull pose` for a skinned model (issue 22): the skeleton sampled at each time, one JSON object
// per time with the chosen joint's pose, and on request every joint's world and skin matrix and the
// skinned vertex positions.
#pragma once

#include <string>
#include <vector>

namespace qs::app {

struct SkinnedPoseOptions {
  std::string model;      // .m3d (or .gltf/.glb, read by the glTF skin importer)
  std::string animation;  // clip name or index; empty: the first
  std::string node;       // the joint whose pose leads each line, name or index; empty: joint 0
  std::string skin = "lbs";
  bool joints = false, vertices = false;
  std::vector<double> times;
};

// Prints the lines and returns the exit code: 0, or 1 (printed as "FILE: what is wrong") for a model
// that cannot be read or a clip or joint that is not in it.
int run_skinned_pose(const SkinnedPoseOptions& o);

}  // namespace qs::app
