// A stand-in for src/anim/skeleton.cpp (the skeleton branch's, issue 22) while that file is not in the
// tree: the plain definitions of anim/skeleton.h that the glTF rig tests and the skin fuzz target need,
// with none of its checks. tests/support/CMakeLists.txt builds it only when src/anim/skeleton.cpp is
// missing, so the real one replaces it as soon as it lands. Never linked into the product.
#include <cmath>

#include "anim/clip.h"
#include "anim/skeleton.h"

namespace qs::anim {

Skeleton Skeleton::build(std::vector<Joint> joints) {
  Skeleton s;
  for (Joint& j : joints) {
    const math::Quat& q = j.rest.rotation;
    const float n = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w);
    j.rest.rotation = {q.x / n, q.y / n, q.z / n, q.w / n};
  }
  s.joints_ = std::move(joints);
  return s;
}

int Skeleton::find(std::string_view name) const {
  for (std::size_t i = 0; i < joints_.size(); ++i)
    if (joints_[i].name == name) return int(i);
  return -1;
}

float SkeletalAnimation::start_time() const {
  float t = 0.0f;
  bool any = false;
  for (const Clip& c : joints)
    if (!c.empty()) t = any ? std::min(t, c.start_time()) : c.start_time(), any = true;
  return t;
}

float SkeletalAnimation::end_time() const {
  float t = 0.0f;
  for (const Clip& c : joints)
    if (!c.empty()) t = std::max(t, c.end_time());
  return t;
}

Skin Skin::build(std::vector<std::uint32_t> joints, std::vector<glm::mat4> inverse_bind, std::size_t) {
  Skin s;
  if (inverse_bind.empty()) inverse_bind.assign(joints.size(), glm::mat4(1.0f));
  s.joints_ = std::move(joints);
  s.inverse_bind_ = std::move(inverse_bind);
  return s;
}

void sample_locals(const Skeleton& skeleton, const SkeletalAnimation& animation, float t,
                   std::span<Pose> locals) {
  for (std::size_t i = 0; i < skeleton.size(); ++i)
    locals[i] = animation.joints[i].empty() ? skeleton.joints()[i].rest : animation.joints[i].sample(t);
}

void compose_world(const Skeleton& skeleton, std::span<const Pose> locals, std::span<glm::mat4> world,
                   const glm::mat4& root) {
  for (std::size_t i = 0; i < skeleton.size(); ++i) {
    const int p = skeleton.joints()[i].parent;
    world[i] = (p < 0 ? root : world[std::size_t(p)]) * world_matrix(locals[i]);
  }
}

void skin_palette(const Skin& skin, std::span<const glm::mat4> world, std::span<glm::mat4> palette) {
  for (std::size_t k = 0; k < skin.size(); ++k) palette[k] = world[skin.joints()[k]] * skin.inverse_bind()[k];
}

}  // namespace qs::anim
