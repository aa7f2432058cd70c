// A row of teeth laid along a half-elliptic dental arch, mirrored in x: per side two incisors, a
// canine, two premolars and three molars, each a crown shaped for its kind.
#pragma once

#include <vector>

#include <glm/vec3.hpp>

namespace qs::skullgen {

struct Arch {
  float z_center;           // the arch is an ellipse around (0, z_center) in the xz plane
  float half_width, depth;  // its x and z radii; the front tooth sits at z_center - depth
  float bite_y;             // height of the biting edge at the front tooth
  float rise;               // how much the biting edge rises per unit backward (the occlusal plane's tilt)
  bool upper;               // upper crowns grow up from the biting edge, lower ones down
  float scale;              // crown widths relative to the upper teeth's
};

enum class ToothKind { Incisor, Canine, Premolar, Molar };

struct Tooth {
  ToothKind kind;
  glm::vec3 center, along, out;  // along the arch, and radially outward (both horizontal)
  glm::vec3 half;                // half extents: along, up, out
  float bite_sign;               // +1: the biting edge is at +y (lower teeth), -1 at -y (upper)
};

std::vector<Tooth> lay_teeth(const Arch& arch);
// Distance to the nearest crown; p is already mirrored to x >= 0.
float teeth_sdf(const std::vector<Tooth>& teeth, glm::vec3 p);

}  // namespace qs::skullgen
