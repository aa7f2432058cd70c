// The stylised skull as two signed distance fields, in the book's model units: +y up, the face
// toward -z, pitched 25 degrees face-up like the book's skull, about 6.0 wide, 6.8 tall and 9.1 deep,
// resting on y = 0 and centred in x and z.
#pragma once

#include <glm/vec3.hpp>

namespace qs::skullgen {

// Cranium, face, maxilla and the upper teeth: one closed part.
float cranium_sdf(glm::vec3 p);
// Mandible with the lower teeth: the second part (it touches the cranium at the jaw joints).
float mandible_sdf(glm::vec3 p);

// A box that contains both parts (with room to spare).
inline constexpr glm::vec3 kBoundsLo{-3.6f, -3.0f, -6.5f};
inline constexpr glm::vec3 kBoundsHi{3.6f, 8.5f, 6.5f};

}  // namespace qs::skullgen
