// The compare grid's triangle cull. A compare cell is small (six cells at 800x600 are 399x198), so
// most of the skull's triangles there are far below a pixel: at t = 0 only about 5 % of them can
// touch a pixel centre, and half of the rest face away. lavapipe still fetches, shades, assembles
// and sets up every triangle it is given, on one thread, so six cells cost six skulls
// (docs/performance.md). This drops, on the CPU before drawing, the triangles that cannot produce a
// fragment (facing away, or covering no pixel centre: first by their box, then the small ones centre
// by centre), keeping the others in their order: a dropped triangle writes no colour and no depth, and
// the kept ones are the same vertices drawn in the same order, so the pixels are the same bytes as
// drawing the whole mesh. Every test is conservative by kCullMargin pixels, far more than the
// difference between this float transform and the device's (and its 1/256-pixel snapping).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace qs::render {

// Pixels: how far a vertex may land from where the device puts it, and still be culled correctly.
// lavapipe snaps to 1/256 pixel (at most 1/512 off), and its float transform (world, then view_proj)
// differs from ours (one product matrix) by an estimated 1e-4 pixel in a cell (float rounding, not
// measured): 1/64 is 7 times their sum. (It was 1/32; with the centre-by-centre pass, halving it took
// the skull's triangles kept in a cell from 12 % to 8 %, docs/performance.md.)
inline constexpr float kCullMargin = 1.0f / 64.0f;

struct CullViewport {
  float width = 0.0f, height = 0.0f;  // the viewport's size in pixels (its offset is a whole pixel)
  bool front_clockwise = true;        // VK_FRONT_FACE_CLOCKWISE with back-face culling
  // One sample per pixel, at its centre: only then can a triangle be dropped for missing every
  // centre (with MSAA only the back-facing ones are dropped).
  bool single_sample = true;
};

// Contract: `indices` is a triangle list into `positions`; `clip_from_object` maps an object-space
// position to clip space (projection * view * world). Appends to `out` the indices of every triangle
// that may cover a sample of the viewport, in their order; drops a triangle only if all three
// vertices are in front of the eye (w > 0) and it faces away by more than the margin, or (single-sampled
// only) its screen bounding box, grown by kCullMargin, holds no pixel centre, or none of the at most 16
// centres there could be covered with its vertices moved by up to kCullMargin on each axis.
void cull_triangles(std::span<const glm::vec3> positions, std::span<const std::uint32_t> indices,
                    const glm::mat4& clip_from_object, const CullViewport& viewport,
                    std::vector<std::uint32_t>& out);

// The per-vertex arrays cull_triangles fills (kept by a caller that culls every frame, for their
// capacity): the vertices in pixels for the facing test, and their pixel-centre gap codes, 4 bytes a
// vertex so that a mesh's fit in the cache the triangle pass reads them from in mesh order.
struct CullScratch {
  std::vector<glm::vec2> xy;
  std::vector<std::uint32_t> gaps;
};
// The same, with the caller's scratch.
void cull_triangles(std::span<const glm::vec3> positions, std::span<const std::uint32_t> indices,
                    const glm::mat4& clip_from_object, const CullViewport& viewport,
                    std::vector<std::uint32_t>& out, CullScratch& scratch);

}  // namespace qs::render
