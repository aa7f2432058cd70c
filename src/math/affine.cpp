#include "math/affine.h"

namespace qs::math {

// XMMatrixAffineTransformation(S, 0, Q, P) = S · R(Q) · T in row-vector form; with column vectors that
// is M = T · R · S: column j of the rotation scaled by S_j, translation in column 3.
glm::mat4 affine_transformation(glm::vec3 scale, Quat rotation, glm::vec3 translation) {
  const glm::mat3 r = to_matrix(rotation);
  glm::mat4 m(1.0f);
  m[0] = glm::vec4(r[0] * scale.x, 0.0f);
  m[1] = glm::vec4(r[1] * scale.y, 0.0f);
  m[2] = glm::vec4(r[2] * scale.z, 0.0f);
  m[3] = glm::vec4(translation, 1.0f);
  return m;
}

}  // namespace qs::math
