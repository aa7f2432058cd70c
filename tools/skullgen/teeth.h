// A row of teeth laid along a half-elliptic dental arch, mirrored in x.
#pragma once

#include <vector>

#include <glm/vec3.hpp>

namespace qs::skullgen {

struct Arch {
  float z_center;           // the arch is an ellipse around (0, z_center) in the xz plane
  float half_width, depth;  // its x and z radii; the front tooth sits at z_center - depth
  float y_low, y_high;      // vertical extent of every crown
  bool upper;               // the canine reaches further toward the bite: down for upper teeth, up for lower
};

struct Tooth {
  glm::vec3 center, along, out;  // along the arch, and radially outward (both horizontal)
  glm::vec3 half;                // half extents: along, up, out
  float round;
};

// Incisor, incisor, canine, two premolars, two molars for the x >= 0 half, spaced by arc length.
std::vector<Tooth> lay_teeth(const Arch& arch);
// Distance to the nearest tooth; p is already mirrored to x >= 0.
float teeth_sdf(const std::vector<Tooth>& teeth, glm::vec3 p);

}  // namespace qs::skullgen
