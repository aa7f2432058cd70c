// GPU skinning on lavapipe with validation (issue 22): the twist rig in the skull's place, its tip twisted
// ~170°, drawn by the vertex shader with LBS and with DQS in one renderer. The two images must differ
// where the two skinnings move vertices apart (CPU anim::skin_lbs vs anim::skin_dqs, projected with the
// renderer's camera) and be identical everywhere else; switching back to LBS gives the first frame's
// bytes again. The compare grid of the two (--compare-skin) holds in each cell the bytes of the single
// view of that skinning rendered at the cell's size. An .m3d stands mirrored as Luna's demo places it.
#include <gtest/gtest.h>

#include <glm/ext/matrix_transform.hpp>
#include <glm/ext/scalar_constants.hpp>
#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "anim/skinning.h"
#include "app/core/skin_player.h"
#include "assets/gltf_skin.h"
#include "assets/load_mesh.h"
#include "assets/m3d_loader.h"
#include "gpu/context.h"
#include "render/compare_grid.h"
#include "render/renderer.h"
#include "support/offscreen_frames.h"

namespace {

using namespace qs;

constexpr VkExtent2D kExtent{320, 240};
constexpr float kTwistTime = 1.04f;  // the rig's key at frame 25: tip twisted 170°, middle bent 60°

using Box = test::PixelBox;

// test::render_frames with this suite's textures and shaders.
std::vector<std::vector<std::uint8_t>> render_frames(gpu::Context& ctx, const render::Scene& scene,
                                                     VkExtent2D extent,
                                                     std::span<const render::FrameInput> frames) {
  return test::render_frames(ctx, scene, extent, frames, QS_TEST_ASSET_DIR "/textures", QS_TEST_SHADER_DIR);
}

// The pixel box around every vertex that LBS and DQS put more than 1e-3 (model units) apart, both
// positions projected as the renderer does, grown by 3 pixels for rasterisation and shading spread.
Box twist_box(const assets::SkinnedModel& m, std::span<const glm::mat4> palette, const glm::mat4& world,
              const render::Camera& cam) {
  const std::size_t n = m.mesh.positions.size();
  std::vector<glm::vec3> lbs(n), dqs(n), no_normals;
  const anim::SkinInput in{m.mesh.positions, {}, m.influences.joints, m.influences.weights};
  anim::skin_lbs(palette, in, lbs, no_normals);
  std::vector<anim::DqsJoint> dq(palette.size());
  anim::dqs_joints(palette, dq);
  anim::skin_dqs(palette, dq, in, dqs, no_normals);
  const glm::mat4 clip = render::projection_matrix(cam, float(kExtent.width) / float(kExtent.height)) *
                         render::view_matrix(cam) * world;
  Box box;
  for (std::size_t v = 0; v < n; ++v) {
    if (glm::distance(lbs[v], dqs[v]) < 1e-3f) continue;
    for (const glm::vec3& p : {lbs[v], dqs[v]}) {
      const glm::vec4 c = clip * glm::vec4(p, 1.0f);
      box.add(int((c.x / c.w + 1.0f) * 0.5f * kExtent.width),
              int((c.y / c.w + 1.0f) * 0.5f * kExtent.height));
    }
  }
  box.x0 -= 3, box.y0 -= 3, box.x1 += 3, box.y1 += 3;
  return box;
}

TEST(Skinning, LbsAndDqsDifferOnlyWhereTheTwistIs) {
  const assets::SkinnedModel model = assets::load_gltf_skinned(QS_TEST_ASSET_DIR "/models/twist_rig.glb");
  const assets::Mesh skull = assets::load_mesh(QS_TEST_ASSET_DIR "/models/skull.glb");
  const render::Scene scene = app::make_skinned_scene(model, skull.bounds);
  ASSERT_TRUE(scene.skin.has_value());
  app::SkinPlayer player(model);
  const std::vector<glm::mat4> palette(player.palette(kTwistTime).begin(), player.palette(kTwistTime).end());
  const glm::mat4 placed = test::near_skull_world();
  const glm::mat4 world = placed * scene.items[0].world;  // item 0 is the skull's: the rig's fit
  ASSERT_TRUE(scene.items[0].animated);
  const Box box = twist_box(model, palette, world, scene.camera);
  ASSERT_GT(box.x1, box.x0);

  gpu::Context ctx({.validate = true});
  std::vector<render::FrameInput> inputs;
  for (const render::SkinMode m : {render::SkinMode::kLbs, render::SkinMode::kDqs, render::SkinMode::kLbs})
    inputs.push_back({.skull_world = placed, .tag = inputs.size(), .palette = palette, .skin = m});
  const std::vector<std::vector<std::uint8_t>> frames = render_frames(ctx, scene, kExtent, inputs);
  EXPECT_EQ(ctx.validation_messages(), 0u);
  EXPECT_EQ(frames[0], frames[2]) << "LBS again after a DQS frame must give the first LBS frame's bytes";

  int inside = 0, outside = 0;
  for (int y = 0; y < int(kExtent.height); ++y)
    for (int x = 0; x < int(kExtent.width); ++x) {
      const std::size_t i = (std::size_t(y) * kExtent.width + x) * 4;
      if (std::equal(&frames[0][i], &frames[0][i + 4], &frames[1][i])) continue;
      (box.contains(x, y) ? inside : outside)++;
    }
  EXPECT_EQ(outside, 0) << "pixels differ outside the twist's box [" << box.x0 << ", " << box.x1 << "] x ["
                        << box.y0 << ", " << box.y1 << "]";
  // The pinch: LBS loses most of the tube's width at the twist, so many pixels change there.
  EXPECT_GT(inside, 300);
}

// Cell `c` of a grid_extent image as its own kExtent-sized RGBA image.
std::vector<std::uint8_t> cell_pixels(const std::vector<std::uint8_t>& image, VkExtent2D image_extent,
                                      const render::CellRect& r) {
  std::vector<std::uint8_t> out;
  for (std::uint32_t y = 0; y < r.height; ++y) {
    const auto row = image.begin() + std::ptrdiff_t(((std::size_t(r.y) + y) * image_extent.width + r.x) * 4);
    out.insert(out.end(), row, row + std::ptrdiff_t(r.width) * 4);
  }
  return out;
}

TEST(Skinning, CompareSkinCellsHoldTheSingleViewsBytes) {
  const assets::SkinnedModel model = assets::load_gltf_skinned(QS_TEST_ASSET_DIR "/models/twist_rig.glb");
  const assets::Mesh skull = assets::load_mesh(QS_TEST_ASSET_DIR "/models/skull.glb");
  const render::Scene scene = app::make_skinned_scene(model, skull.bounds);
  app::SkinPlayer player(model);
  const std::vector<glm::mat4> palette(player.palette(kTwistTime).begin(), player.palette(kTwistTime).end());
  const glm::mat4 placed = test::near_skull_world();
  // Two cells of kExtent, one above the other (the grid's layout for two cells in this image).
  constexpr VkExtent2D grid_extent{kExtent.width, 2 * kExtent.height + render::kCellGap};
  const render::GridLayout grid = render::grid_layout(grid_extent.width, grid_extent.height, 2);
  ASSERT_EQ(grid.cells.size(), 2u);
  ASSERT_EQ(grid.cells[0].width, kExtent.width);
  ASSERT_EQ(grid.cells[1].height, kExtent.height);
  const glm::mat4 cells[] = {placed, placed};
  using render::SkinMode;
  const SkinMode lbs_dqs[] = {SkinMode::kLbs, SkinMode::kDqs}, dqs_lbs[] = {SkinMode::kDqs, SkinMode::kLbs},
                 lbs_lbs[] = {SkinMode::kLbs, SkinMode::kLbs}, dqs_dqs[] = {SkinMode::kDqs, SkinMode::kDqs};
  const auto grid_in = [&](std::uint64_t tag, std::span<const SkinMode> skins) {
    return render::FrameInput{
        .skull_world = placed, .tag = tag, .cells = cells, .palette = palette, .cell_skins = skins};
  };
  gpu::Context ctx({.validate = true});
  // Frame 4 repeats frame 0 from the static-layer cache.
  const render::FrameInput grids[] = {grid_in(0, lbs_dqs), grid_in(1, dqs_lbs), grid_in(2, lbs_lbs),
                                      grid_in(3, dqs_dqs), grid_in(4, lbs_dqs)};
  const auto got = render_frames(ctx, scene, grid_extent, grids);
  const render::FrameInput single[] = {
      {.skull_world = placed, .tag = 0, .palette = palette, .skin = SkinMode::kLbs},
      {.skull_world = placed, .tag = 1, .palette = palette, .skin = SkinMode::kDqs}};
  const auto want = render_frames(ctx, scene, kExtent, single);
  EXPECT_EQ(ctx.validation_messages(), 0u);
  EXPECT_TRUE(got[0] == got[4]);
  ASSERT_TRUE(want[0] != want[1]);
  const auto cell = [&](std::size_t frame, std::size_t c) {
    return cell_pixels(got[frame], grid_extent, grid.cells[c]);
  };
  // The first cell, at the image's origin, holds the single view's bytes: LBS in LBS | DQS, DQS in DQS | LBS.
  EXPECT_TRUE(cell(0, 0) == want[0]) << "LBS | DQS: the LBS cell is not the --skin lbs view";
  EXPECT_TRUE(cell(1, 0) == want[1]) << "DQS | LBS: the DQS cell is not the --skin dqs view";
  // The second cell is drawn 242 rows down, where the viewport's offset rounds a few edge samples
  // differently; it equals the same skinning's cell of a grid skinned one way throughout.
  EXPECT_TRUE(cell(0, 1) == cell(3, 1)) << "LBS | DQS: the DQS cell is not DQS | DQS's";
  EXPECT_TRUE(cell(1, 1) == cell(2, 1)) << "DQS | LBS: the LBS cell is not LBS | LBS's";
  EXPECT_TRUE(cell(0, 1) != cell(2, 1)) << "the second cell is not skinned by its own mode";
}

// The book's placement of an .m3d (docs/skinning.md): tests/data/m3d/marker.m3d, a board with a flag
// on its +x side, must show the flag on the side Luna's SkinnedMesh demo puts it, front faces visible
// and lit; the same board wound the other way (marker_book_wound.m3d) must give the same bytes.
TEST(Skinning, AnM3dStandsAsTheBookPlacesItMirroredAndFrontFacing) {
  // The demo's world for its soldier, in its row-vector form scale(0.05, 0.05, -0.05) · rotationY(π) ·
  // translation(0, 0, -5), i.e. T · R · S on column vectors; x is to the right for a camera looking
  // along +z in the book's axes and ours (render::Camera's default).
  const glm::mat4 I(1.0f);
  const glm::mat4 book = glm::translate(I, {0.0f, 0.0f, -5.0f}) *
                         glm::rotate(I, glm::pi<float>(), glm::vec3(0.0f, 1.0f, 0.0f)) *
                         glm::scale(I, {0.05f, 0.05f, -0.05f});
  const float flag_side = (book * glm::vec4(1.75f, 3.5f, 0.0f, 1.0f)).x - (book * glm::vec4(0, 2, 0, 1)).x;
  ASSERT_NE(flag_side, 0.0f);

  const assets::Mesh skull = assets::load_mesh(QS_TEST_ASSET_DIR "/models/skull.glb");
  const glm::mat4 placed = test::near_skull_world();
  const glm::mat4 away = glm::translate(I, {0.0f, 0.0f, -1000.0f});  // behind the camera
  gpu::Context ctx({.validate = true});
  std::vector<std::vector<std::uint8_t>> shots;
  render::Scene scene;
  for (const char* file : {"marker.m3d", "marker_book_wound.m3d"}) {
    const assets::SkinnedModel model = assets::load_m3d(std::string(QS_TEST_DATA_DIR "/m3d/") + file).model;
    scene = app::make_skinned_scene(model, skull.bounds);
    const render::FrameInput frames[] = {{.skull_world = placed, .tag = 0}, {.skull_world = away, .tag = 1}};
    const auto got = render_frames(ctx, scene, kExtent, frames);
    shots.insert(shots.end(), got.begin(), got.end());
  }
  EXPECT_EQ(ctx.validation_messages(), 0u);
  EXPECT_TRUE(shots[0] == shots[2]) << "both windings must give the same picture";
  EXPECT_TRUE(shots[1] == shots[3]);

  // The board's pixels: where the frame with it differs from the frame without it.
  Box box;
  std::vector<std::pair<int, int>> board;
  for (int y = 0; y < int(kExtent.height); ++y)
    for (int x = 0; x < int(kExtent.width); ++x) {
      const std::size_t i = (std::size_t(y) * kExtent.width + x) * 4;
      if (std::equal(&shots[0][i], &shots[0][i + 4], &shots[1][i])) continue;
      box.add(x, y);
      board.emplace_back(x, y);
    }
  // Back faces are culled: an inside-out board would leave no pixel.
  ASSERT_GT(board.size(), 1000u);
  // The flag widens the top quarter to one side: those rows' mean x lies to that side of the lower
  // half's (the board alone).
  double top_x = 0.0, low_x = 0.0;
  int top = 0, low = 0;
  for (const auto& [x, y] : board) {
    if (y < box.y0 + (box.y1 - box.y0) / 4) top_x += x, ++top;
    if (y > (box.y0 + box.y1) / 2) low_x += x, ++low;
  }
  ASSERT_GT(top, 0);
  ASSERT_GT(low, 0);
  top_x /= top, low_x /= low;
  EXPECT_GT(std::abs(top_x - low_x), 5.0) << "no flag found";
  EXPECT_EQ(top_x > low_x, flag_side > 0.0f)
      << "the flag's rows average x " << top_x << ", the board's lower half " << low_x
      << "; the book puts the flag on the " << (flag_side > 0.0f ? "right" : "left");
  // The lit side faces the camera: the file's normal through the item's world points back at the eye.
  const glm::vec3 n = glm::mat3(placed * scene.items[0].world) * glm::vec3(0.0f, 0.0f, -1.0f);
  EXPECT_LT(glm::dot(n, scene.camera.look), 0.0f);
}

}  // namespace
