#include "math/affine.h"

namespace qs::math {

// XMMatrixAffineTransformation(S, 0, Q, P) = S · R(Q) · T in row-vector form; with column vectors that
// is M = T · R · S: column j of the rotation scaled by S_j, translation in column 3. Column j of GLM's
// rotation to_matrix(q) is row j of to_row_matrix(q); the entries are written out here with the same
// expressions (so the same floats) to build the matrix in registers: through the 3x3 temporaries it cost
// about half of a sample → matrix in bench/anim_bench.
glm::mat4 affine_transformation(glm::vec3 scale, Quat rotation, glm::vec3 translation) {
  const float x = rotation.x, y = rotation.y, z = rotation.z, w = rotation.w;
  const float sx = scale.x, sy = scale.y, sz = scale.z;
  return glm::mat4(glm::vec4((1 - 2 * y * y - 2 * z * z) * sx, (2 * x * y + 2 * z * w) * sx,
                             (2 * x * z - 2 * y * w) * sx, 0.0f),
                   glm::vec4((2 * x * y - 2 * z * w) * sy, (1 - 2 * x * x - 2 * z * z) * sy,
                             (2 * y * z + 2 * x * w) * sy, 0.0f),
                   glm::vec4((2 * x * z + 2 * y * w) * sz, (2 * y * z - 2 * x * w) * sz,
                             (1 - 2 * x * x - 2 * y * y) * sz, 0.0f),
                   glm::vec4(translation, 1.0f));
}

}  // namespace qs::math
