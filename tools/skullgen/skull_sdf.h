// The stylised skull as two signed distance fields, in the book's model units: +y up, the face
// toward -z, about 6.2 wide, 6.9 tall and 9 deep with the chin at y = 0.
#pragma once

#include <glm/vec3.hpp>

namespace qs::skullgen {

// Cranium, face, maxilla and the upper teeth: one closed part.
float cranium_sdf(glm::vec3 p);
// Mandible with the lower teeth: the second part (it touches the cranium at the jaw joints).
float mandible_sdf(glm::vec3 p);

// A box that contains both parts.
inline constexpr glm::vec3 kBoundsLo{-3.4f, -0.3f, -4.8f};
inline constexpr glm::vec3 kBoundsHi{3.4f, 7.2f, 4.8f};

}  // namespace qs::skullgen
