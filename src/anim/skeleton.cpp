// Skeletons: validation at build (Skeleton::build, Skin::build) and the three jobs (sample_locals,
// compose_world, skin_palette), which only read what build checked and write the caller's spans.
#include "anim/skeleton.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/gtc/matrix_inverse.hpp>

#include "base/format_number.h"

namespace qs::anim {
namespace {

using base::shortest;

bool finite3(glm::vec3 v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}
bool bounded3(glm::vec3 v) {
  return std::fabs(v.x) <= kMaxMagnitude && std::fabs(v.y) <= kMaxMagnitude &&
         std::fabs(v.z) <= kMaxMagnitude;
}

// The rest pose rules of Skeleton::build; normalizes the rotation.
void check_rest(Pose& rest, const std::string& name) {
  if (!finite3(rest.translation) || !bounded3(rest.translation))
    throw SkeletonError(name + ".rest.translation: must be finite, each component within ±" +
                        shortest(kMaxMagnitude));
  if (!finite3(rest.scale) || !bounded3(rest.scale) ||
      !(rest.scale.x > 0.0f && rest.scale.y > 0.0f && rest.scale.z > 0.0f))
    throw SkeletonError(name + ".rest.scale: every component must be finite, greater than 0 and at most " +
                        shortest(kMaxMagnitude));
  const float n = math::norm(rest.rotation);
  if (!std::isfinite(n) || !(n > 0.0f))
    throw SkeletonError(name + ".rest.rotation: must be a non-zero finite quaternion");
  rest.rotation = math::scale(rest.rotation, 1.0f / n);
}

bool finite_matrix(const glm::mat4& m) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      if (!std::isfinite(m[c][r])) return false;
  return true;
}

bool affine_row(const glm::mat4& m) {
  return m[0][3] == 0.0f && m[1][3] == 0.0f && m[2][3] == 0.0f && m[3][3] == 1.0f;
}

// a · b for a b whose bottom row is (0, 0, 0, 1): column j of the product is a's columns weighted by
// b's column j, the last row's zero terms left out (the same sums as the full product).
[[gnu::always_inline]] inline glm::mat4 mul_affine(const glm::mat4& a, const glm::mat4& b) {
  glm::mat4 r;
  for (int j = 0; j < 3; ++j) r[j] = a[0] * b[j][0] + a[1] * b[j][1] + a[2] * b[j][2];
  r[3] = a[0] * b[3][0] + a[1] * b[3][1] + a[2] * b[3][2] + a[3];
  return r;
}

// a · world_matrix(p) without the local matrix in memory: its columns (math::affine_transformation's
// expressions, so the same floats) are weighted into a's columns at once. a may be any matrix.
[[gnu::always_inline]] inline glm::mat4 mul_pose(const glm::mat4& a, const Pose& p) {
  const float x = p.rotation.x, y = p.rotation.y, z = p.rotation.z, w = p.rotation.w;
  const float sx = p.scale.x, sy = p.scale.y, sz = p.scale.z;
  const glm::vec3 c0((1 - 2 * y * y - 2 * z * z) * sx, (2 * x * y + 2 * z * w) * sx,
                     (2 * x * z - 2 * y * w) * sx);
  const glm::vec3 c1((2 * x * y - 2 * z * w) * sy, (1 - 2 * x * x - 2 * z * z) * sy,
                     (2 * y * z + 2 * x * w) * sy);
  const glm::vec3 c2((2 * x * z + 2 * y * w) * sz, (2 * y * z - 2 * x * w) * sz,
                     (1 - 2 * x * x - 2 * y * y) * sz);
  const glm::vec3& t = p.translation;
  return glm::mat4(a[0] * c0.x + a[1] * c0.y + a[2] * c0.z, a[0] * c1.x + a[1] * c1.y + a[2] * c1.z,
                   a[0] * c2.x + a[1] * c2.y + a[2] * c2.z, a[0] * t.x + a[1] * t.y + a[2] * t.z + a[3]);
}

}  // namespace

Skeleton Skeleton::build(std::vector<Joint> joints) {
  if (joints.empty()) throw SkeletonError("joints: must have at least one joint");
  if (joints.size() > kMaxJoints)
    throw SkeletonError("joints: " + std::to_string(joints.size()) + " joints, at most " +
                        std::to_string(kMaxJoints) + " are supported");
  Skeleton s;
  s.parents_.reserve(joints.size());
  for (std::size_t i = 0; i < joints.size(); ++i) {
    const std::string name = "joints[" + std::to_string(i) + "]";
    const int p = joints[i].parent;
    if (p < -1 || (p >= 0 && static_cast<std::size_t>(p) >= i))
      throw SkeletonError(name + ".parent: must be -1 or less than " + std::to_string(i) + " (" +
                          std::to_string(p) + ")");
    check_rest(joints[i].rest, name);
    s.parents_.push_back(p);
  }
  s.joints_ = std::move(joints);
  return s;
}

int Skeleton::find(std::string_view name) const {
  for (std::size_t i = 0; i < joints_.size(); ++i)
    if (joints_[i].name == name) return static_cast<int>(i);
  return -1;
}

float SkeletalAnimation::start_time() const {
  float t = std::numeric_limits<float>::infinity();
  for (const Clip& c : joints)
    if (!c.empty()) t = std::min(t, c.start_time());
  return std::isfinite(t) ? t : 0.0f;
}

float SkeletalAnimation::end_time() const {
  float t = -std::numeric_limits<float>::infinity();
  for (const Clip& c : joints)
    if (!c.empty()) t = std::max(t, c.end_time());
  return std::isfinite(t) ? t : 0.0f;
}

Skin Skin::build(std::vector<std::uint32_t> joints, std::vector<glm::mat4> inverse_bind,
                 std::size_t skeleton_size) {
  if (joints.empty()) throw SkeletonError("skin.joints: must have at least one joint");
  if (joints.size() > kMaxJoints)
    throw SkeletonError("skin.joints: " + std::to_string(joints.size()) + " joints, at most " +
                        std::to_string(kMaxJoints) + " are supported");
  for (std::size_t k = 0; k < joints.size(); ++k)
    if (joints[k] >= skeleton_size)
      throw SkeletonError("skin.joints[" + std::to_string(k) + "]: joint " + std::to_string(joints[k]) +
                          " is not in the skeleton (" + std::to_string(skeleton_size) + " joints)");
  if (inverse_bind.empty()) inverse_bind.assign(joints.size(), glm::mat4(1.0f));
  if (inverse_bind.size() != joints.size())
    throw SkeletonError("skin.inverse_bind: " + std::to_string(inverse_bind.size()) + " matrices for " +
                        std::to_string(joints.size()) + " joints (expected one per joint, or none)");
  Skin s;
  for (std::size_t k = 0; k < inverse_bind.size(); ++k) {
    const glm::mat4& m = inverse_bind[k];
    const std::string name = "skin.inverse_bind[" + std::to_string(k) + "]";
    if (!finite_matrix(m)) throw SkeletonError(name + ": must be finite");
    const float det = glm::determinant(m);
    if (!std::isfinite(det) || !(std::fabs(det) > 1e-12f))
      throw SkeletonError(name + ": not invertible (determinant " + shortest(det) + ")");
    s.affine_ = s.affine_ && affine_row(m);
  }
  s.joints_ = std::move(joints);
  s.inverse_bind_ = std::move(inverse_bind);
  return s;
}

void sample_locals(const Skeleton& skeleton, const SkeletalAnimation& animation, float t,
                   std::span<Pose> locals) {
  const std::span<const Joint> joints = skeleton.joints();
  const std::size_t clips = std::min(animation.joints.size(), joints.size());
  for (std::size_t i = 0; i < clips; ++i)
    locals[i] = animation.joints[i].empty() ? joints[i].rest : animation.joints[i].sample(t);
  for (std::size_t i = clips; i < joints.size(); ++i) locals[i] = joints[i].rest;
}

void sample_locals(const Skeleton& skeleton, const SkeletalAnimation& animation, float t,
                   std::span<Pose> locals, std::span<std::array<std::size_t, 3>> cursors) {
  const std::span<const Joint> joints = skeleton.joints();
  const std::size_t clips = std::min(animation.joints.size(), joints.size());
  for (std::size_t i = 0; i < clips; ++i)
    locals[i] = animation.joints[i].empty() ? joints[i].rest : animation.joints[i].sample(t, cursors[i]);
  for (std::size_t i = clips; i < joints.size(); ++i) locals[i] = joints[i].rest;
}

void compose_world(const Skeleton& skeleton, std::span<const Pose> locals, std::span<glm::mat4> world,
                   const glm::mat4& root) {
  const std::span<const int> parents = skeleton.parents();
  for (std::size_t i = 0; i < parents.size(); ++i) {
    const int p = parents[i];
    world[i] = mul_pose(p < 0 ? root : world[static_cast<std::size_t>(p)], locals[i]);
  }
}

void skin_palette(const Skin& skin, std::span<const glm::mat4> world, std::span<glm::mat4> palette) {
  const std::span<const std::uint32_t> joints = skin.joints();
  const std::span<const glm::mat4> inverse_bind = skin.inverse_bind();
  if (skin.affine()) {
    for (std::size_t k = 0; k < joints.size(); ++k)
      palette[k] = mul_affine(world[joints[k]], inverse_bind[k]);
  } else {
    for (std::size_t k = 0; k < joints.size(); ++k) palette[k] = world[joints[k]] * inverse_bind[k];
  }
}

}  // namespace qs::anim
