// What quatskull computes for a glTF rig, for three.js to check (three_skin.mjs): at each time, every
// joint's world matrix (anim::sample_locals → compose_world) and, for a skinned file, every vertex
// skinned by linear blend (skin_palette, then Σ wᵢ·palette[jᵢ]·p, written out here from the formula),
// all in the book's axes (glTF z negated). One JSON object per line:
//   {"time": t, "joints": [{"node": N, "world": [16]}...], "vertices": [[x, y, z]...]}
//   skin_dump FILE.glb ANIMATION TIME...      (ANIMATION: a name, an index or "all")
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "anim/skeleton.h"
#include "assets/gltf_skin.h"
#include "base/json_write.h"

namespace {

using namespace qs;
using base::json::num;

std::string matrix(const glm::mat4& m) {
  std::vector<float> v;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) v.push_back(m[c][r]);
  return base::json::array(v, [](float x) { return num(x); });
}

std::string vertices(const assets::GltfRig& rig, const std::vector<glm::mat4>& palette) {
  std::vector<std::string> out;
  for (std::size_t v = 0; v < rig.mesh.positions.size(); ++v) {
    glm::vec4 p(0.0f);
    for (std::size_t k = 0; k < 4; ++k)
      p += rig.influences.weights[v][int(k)] *
           (palette[rig.influences.joints[v][k]] * glm::vec4(rig.mesh.positions[v], 1.0f));
    out.push_back(base::json::numbers({p.x, p.y, p.z}));
  }
  return base::json::array(out, [](const std::string& s) { return s; });
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: skin_dump FILE.glb ANIMATION TIME...\n");
    return 2;
  }
  try {
    const assets::GltfRig rig = assets::load_gltf_rig(argv[1], {argv[2], ""});
    const anim::Skeleton skeleton = anim::Skeleton::build(rig.joints);
    const bool skinned = rig.skinned_node >= 0;
    const anim::Skin skin =
        skinned ? anim::Skin::build(rig.skin_joints, rig.inverse_bind, skeleton.size()) : anim::Skin();
    std::vector<anim::Pose> locals(skeleton.size());
    std::vector<glm::mat4> world(skeleton.size()), palette(skin.size());
    for (int i = 3; i < argc; ++i) {
      const float t = std::strtof(argv[i], nullptr);
      anim::sample_locals(skeleton, rig.animation, t, locals);
      anim::compose_world(skeleton, locals, world);
      std::vector<base::json::Field> fields = {{"time", num(t)}};
      std::vector<std::string> joints;
      for (std::size_t j = 0; j < skeleton.size(); ++j)
        joints.push_back(base::json::object(
            {{"node", num(std::uint64_t(rig.node_of_joint[j]))}, {"world", matrix(world[j])}}));
      fields.emplace_back("joints", base::json::array(joints, [](const std::string& s) { return s; }));
      if (skinned) {
        anim::skin_palette(skin, world, palette);
        fields.emplace_back("vertices", vertices(rig, palette));
      }
      std::printf("%s\n", base::json::object(fields).c_str());
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
  return 0;
}
