// A glTF node tree drawn by the GPU skinning path (issue 22: "the whole scene follows"): hier.glb's two
// parented cubes in the skull's place, all animations at once, on lavapipe with validation. At two
// times, each cube is drawn where its node's world matrix puts it: collapsing one cube (its palette
// entry scaled to 0, so its triangles are degenerate) changes pixels inside that cube's projected box
// (its vertices times the palette entry, projected as the renderer does) and nowhere else. The palette
// itself is checked against three.js (gltf.threejs_tree.hier.*).
#include <gtest/gtest.h>

#include <glm/ext/matrix_transform.hpp>

#include <algorithm>
#include <vector>

#include "app/core/skin_player.h"
#include "assets/gltf_skin.h"
#include "assets/load_mesh.h"
#include "gpu/context.h"
#include "render/renderer.h"
#include "support/offscreen_frames.h"

namespace {

using namespace qs;

constexpr VkExtent2D kExtent{320, 240};

using Box = test::PixelBox;

// The pixel box around skin joint k's vertices, grown by 2 pixels for rasterisation.
Box cube_box(const assets::SkinnedModel& m, const glm::mat4& palette_k, std::uint16_t k,
             const glm::mat4& world, const render::Camera& cam) {
  const glm::mat4 clip = render::projection_matrix(cam, float(kExtent.width) / float(kExtent.height)) *
                         render::view_matrix(cam) * world * palette_k;
  Box box;
  for (std::size_t v = 0; v < m.mesh.positions.size(); ++v) {
    if (m.influences.joints[v][0] != k) continue;
    const glm::vec4 c = clip * glm::vec4(m.mesh.positions[v], 1.0f);
    box.add(int((c.x / c.w + 1.0f) * 0.5f * kExtent.width), int((c.y / c.w + 1.0f) * 0.5f * kExtent.height));
  }
  box.x0 -= 2, box.y0 -= 2, box.x1 += 2, box.y1 += 2;
  return box;
}

// Pixels of a and b that differ, inside and outside `box`.
std::pair<int, int> differing(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b,
                              const Box& box) {
  int inside = 0, outside = 0;
  for (int y = 0; y < int(kExtent.height); ++y)
    for (int x = 0; x < int(kExtent.width); ++x) {
      const std::size_t i = (std::size_t(y) * kExtent.width + x) * 4;
      if (!std::equal(&a[i], &a[i + 4], &b[i])) (box.contains(x, y) ? inside : outside)++;
    }
  return {inside, outside};
}

TEST(SceneTree, EachCubeIsDrawnAtItsNodesWorldAtTwoTimes) {
  const assets::SkinnedModel model =
      assets::load_gltf_skinned(QS_SOURCE_DIR "/tests/gltf/data/hier.glb", {"all", ""});
  ASSERT_EQ(model.animations.back().name, "all");
  assets::SkinnedModel all = model;
  std::swap(all.animations.front(), all.animations.back());  // SkinPlayer plays the first
  const assets::Mesh skull = assets::load_mesh(QS_SOURCE_DIR "/assets/models/skull.glb");
  const render::Scene scene = app::make_skinned_scene(all, skull.bounds);
  ASSERT_TRUE(scene.skin.has_value());
  ASSERT_TRUE(scene.items[0].animated);
  app::SkinPlayer player(all);
  ASSERT_EQ(player.joints(), 2u);
  const glm::mat4 placed = test::near_skull_world();
  const glm::mat4 world = placed * scene.items[0].world;

  gpu::Context ctx({.validate = true});
  std::vector<std::vector<glm::mat4>> palettes;  // per time: both cubes, cube 0 gone, cube 1 gone
  for (const float t : {0.5f, 1.5f}) {
    const std::span<const glm::mat4> p = player.palette(t);
    palettes.emplace_back(p.begin(), p.end());
    for (std::size_t k = 0; k < 2; ++k) {
      std::vector<glm::mat4> gone(p.begin(), p.end());
      gone[k] = glm::scale(gone[k], glm::vec3(0.0f));
      palettes.push_back(std::move(gone));
    }
  }
  std::vector<render::FrameInput> inputs;
  for (std::uint64_t f = 0; f < 6; ++f)
    inputs.push_back({.skull_world = placed, .tag = f, .palette = palettes[f]});
  const std::vector<std::vector<std::uint8_t>> frames =
      test::render_frames(ctx, scene, kExtent, inputs, QS_SOURCE_DIR "/assets/textures", QS_TEST_SHADER_DIR);
  EXPECT_EQ(ctx.validation_messages(), 0u);
  for (std::size_t ti = 0; ti < 2; ++ti) {
    const std::size_t f = 3 * ti;
    for (std::uint16_t k = 0; k < 2; ++k) {
      const Box box = cube_box(model, palettes[f][k], k, world, scene.camera);
      const auto [inside, outside] = differing(frames[f], frames[f + 1 + k], box);
      EXPECT_EQ(outside, 0) << "time " << ti << ", cube " << k << ": pixels changed outside its box ["
                            << box.x0 << ", " << box.x1 << "] x [" << box.y0 << ", " << box.y1 << "]";
      // About 1600 and 220 to 310 pixels (the parent cube is twice the child's side).
      EXPECT_GT(inside, 100) << "time " << ti << ", cube " << k << ": the cube is not drawn in its box";
    }
  }
  // The child moves against its parent between the two times: the pictures differ.
  EXPECT_NE(frames[0], frames[3]);
}

}  // namespace
