// Small animated glTF files for the animation import tests: nodes and one or more animations whose
// channels are given as key times and flat output numbers, written with GltfBuilder (any field can be
// overridden with raw JSON, so broken files are as easy to write as good ones).
#pragma once

#include <string>
#include <vector>

#include "support/gltf_builder.h"

namespace qs::test {

struct Channel {
  std::string path;  // "translation", "rotation", "scale", "weights", ...
  std::string interpolation = "LINEAR";
  std::vector<float> times;
  std::vector<float> out;  // flat output floats
  int node = 0;
  std::string out_type = "";     // accessor type; default VEC4 for rotation, else VEC3
  std::string target_json = "";  // replaces the whole target object when set
};

struct Animation {
  std::string name = "move";
  std::vector<Channel> channels;
  std::string extra = "";  // appended to the animation object (e.g. ",\"extras\":{...}")
};

// Writes the accessors into `g` and returns the document's "rest" (nodes, scenes, animations).
inline std::string animation_rest(GltfBuilder& g, const std::vector<Animation>& anims,
                                  const std::string& nodes = "[{\"name\":\"skull\"}]") {
  std::string a_json;
  for (const Animation& a : anims) {
    std::string channels, samplers;
    for (std::size_t i = 0; i < a.channels.size(); ++i) {
      const Channel& c = a.channels[i];
      const int in = g.accessor(g.view(c.times), 5126, c.times.size(), "SCALAR");
      const std::string type = !c.out_type.empty() ? c.out_type : c.path == "rotation" ? "VEC4" : "VEC3";
      const std::size_t comps = type == "VEC4" ? 4 : type == "SCALAR" ? 1 : 3;
      const int out = g.accessor(g.view(c.out), 5126, c.out.size() / comps, type.c_str());
      const std::string target =
          !c.target_json.empty() ? c.target_json
                                 : "{\"node\":" + std::to_string(c.node) + ",\"path\":\"" + c.path + "\"}";
      channels +=
          (i ? "," : "") + std::string("{\"sampler\":") + std::to_string(i) + ",\"target\":" + target + "}";
      samplers += (i ? "," : "") + std::string("{\"input\":") + std::to_string(in) +
                  ",\"output\":" + std::to_string(out) + ",\"interpolation\":\"" + c.interpolation + "\"}";
    }
    a_json += (a_json.empty() ? "" : ",") + std::string("{\"name\":\"") + a.name + "\",\"channels\":[" +
              channels + "],\"samplers\":[" + samplers + "]" + a.extra + "}";
  }
  return "\"nodes\":" + nodes + ",\"scenes\":[{\"nodes\":[0]}],\"scene\":0,\"animations\":[" + a_json + "]";
}

}  // namespace qs::test
