// The S·R·T placement matrix of a scale, a rotation and a translation.
#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "math/quat.h"

namespace qs::math {

// Scale, then rotate, then translate — the placement of XMMatrixAffineTransformation(S, 0, Q, P), as a
// GLM column-vector matrix (p' = M·p). `rotation` must be a unit quaternion.
glm::mat4 affine_transformation(glm::vec3 scale, Quat rotation, glm::vec3 translation);

}  // namespace qs::math
