// A skinned model standing in for the skull (issue 22): where it stands in the scene (fitted into the
// skull's box, then placed by the skull's keyframe clip like the skull) and its own skeletal animation,
// played with anim's jobs into the joint palette the renderer's vertex shader skins with. The renderer
// gets matrices only (render::FrameInput::palette); no Vulkan here.
#pragma once

#include <array>
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>

#include "anim/skeleton.h"
#include "assets/mesh.h"
#include "assets/skinned_model.h"
#include "render/scene.h"

namespace qs::app {

// The model-space placement that puts `model`'s bind-pose box into `target`'s box: one uniform scale
// (the model's longest side onto the target's longest side) and the box centre onto the target's
// centre. Uniform and positive, so normals and winding survive and the palette stays rigid (DQS keeps
// its volume). A model with an empty box (a point) is only moved.
glm::mat4 fit_into_box(const assets::Bounds& model, const assets::Bounds& target);

// An .m3d's placement (SkinnedModel::book_placement): Luna's SkinnedMesh demo places its soldier with
// scale (0.05, 0.05, −0.05) (the reflection out of the right-handed axes the data was exported in), then
// a half-turn about y, then an offset: the linear part diag(−0.05, 0.05, 0.05), an x mirror. This keeps
// the mirror and the half-turn, diag(−1, 1, 1), and fits like fit_into_box (the same uniform scale,
// the box centre onto the target's centre). In the item's world, outside the palette: DQS stays rigid.
glm::mat4 book_placement(const assets::Bounds& model, const assets::Bounds& target);

// A world matrix with a negative determinant turns clockwise triangles counter-clockwise on screen.
// Under such a `world`, rewinds `mesh` (swaps each triangle's last two corners) when its triangles, by
// majority, are wound as mesh.h says (cross(b − a, c − a) along the vertex normals), so that the side
// the normals point to stays the front face; triangles already wound against their normals (wound for
// the mirror, as the book's data must be for its pipeline) are kept. Returns whether it rewound.
bool wind_for_world(const glm::mat4& world, assets::Mesh& mesh);

class SkinPlayer {
 public:
  // Keeps the model's skeleton, skin and first animation (the loaders' selected one; none: the rest
  // pose).
  explicit SkinPlayer(const assets::SkinnedModel& model);

  // The skin's palette (world x inverse bind per skin joint, the mesh's space) with the animation at
  // time t looped over its own keys (Luna's SkinnedMesh demo loops its clip): sample_locals (with
  // cursors: a sequence runs forward) -> compose_world -> skin_palette. Valid until the next call.
  std::span<const glm::mat4> palette(float t);
  std::size_t joints() const { return skin_.size(); }
  const std::string& animation_name() const { return animation_.name; }
  float start_time() const { return animation_.start_time(); }
  float end_time() const { return animation_.end_time(); }

 private:
  anim::Skeleton skeleton_;
  anim::Skin skin_;
  anim::SkeletalAnimation animation_;
  std::vector<anim::Pose> locals_;
  std::vector<glm::mat4> world_, palette_;
  std::vector<std::array<std::size_t, 3>> cursors_;
};

// The QuatDemo scene with `model` where the skull flies: its mesh in the skull item's place, fitted
// into `skull`'s box (RenderItem::world, under the clip's matrix; an .m3d by book_placement, its mesh
// wound for it), and its influences as Scene::skin.
render::Scene make_skinned_scene(const assets::SkinnedModel& model, const assets::Bounds& skull);

}  // namespace qs::app
