#include "anim/handedness.h"

namespace qs::anim {

Tracks switch_handedness(Tracks t) {
  const auto mirror_t = [](glm::vec3& v) { v.z = -v.z; };
  const auto mirror_r = [](math::Quat& q) {
    q.x = -q.x;
    q.y = -q.y;
  };
  for (auto* list : {&t.translation.values, &t.translation.in_tangents, &t.translation.out_tangents})
    for (glm::vec3& v : *list) mirror_t(v);
  for (auto* list : {&t.rotation.values, &t.rotation.in_tangents, &t.rotation.out_tangents})
    for (math::Quat& q : *list) mirror_r(q);
  return t;
}

}  // namespace qs::anim
