// Renders through the real Vulkan path (lavapipe) with validation + synchronization validation on:
// front faces are drawn and back faces culled, world -x is on the left, static objects are present in
// every frame slot (dirty counting), and readbacks come back in frame order with their own content.
#include <gtest/gtest.h>

#include <glm/ext/matrix_transform.hpp>

#include "assets/shapes.h"
#include "assets/textures.h"
#include "gpu/context.h"
#include "render/offscreen_target.h"
#include "render/renderer.h"

namespace {

using namespace qs;

// One light shining straight from the camera (+z), no ambient, no specular at the centre of a
// camera-facing surface: a front face there is albedo * 1 = white. If culling were inverted we would
// see the inside of the far hemisphere, whose normals face away from the light: black.
render::Scene probe_scene() {
  render::Scene s;
  s.meshes.push_back(assets::make_sphere(1.0f, 32, 16));
  s.textures = {"white"};
  s.materials = {{.name = "white", .albedo = glm::vec4(1), .fresnel_r0 = glm::vec3(0), .roughness = 1.0f}};
  const glm::mat4 I{1.0f};
  s.items.push_back({.mesh = 0, .material = 0, .animated = true});
  s.items.push_back(
      {.mesh = 0, .material = 0, .world = glm::scale(glm::translate(I, {0, 3.4f, -10}), glm::vec3(0.4f))});
  s.ambient = glm::vec4(0);
  s.lights[0] = {glm::vec3(1), {0, 0, 1}};
  s.clear_color = {0.2f, 0.3f, 0.4f, 1};
  return s;
}

struct Counts {
  int left = 0, right = 0, top = 0;  // bright pixels: left/right half of the lower 2/3, top third
};

Counts count_bright(const std::vector<std::uint8_t>& rgba, VkExtent2D e) {
  Counts c;
  for (std::uint32_t y = 0; y < e.height; ++y)
    for (std::uint32_t x = 0; x < e.width; ++x) {
      const std::uint8_t* p = &rgba[(std::size_t(y) * e.width + x) * 4];
      if (p[0] < 200 || p[1] < 200 || p[2] < 200) continue;
      if (y < e.height / 3)
        ++c.top;
      else
        (x < e.width / 2 ? c.left : c.right)++;
    }
  return c;
}

TEST(Frames, FrontFacesOrientationDirtyObjectsAndReadbackOrder) {
  gpu::Context ctx({.validate = true});
  const VkExtent2D extent{160, 120};
  std::vector<std::uint64_t> tags;
  std::vector<Counts> counts;
  std::uint8_t centre_max = 0;
  {
    const render::Scene scene = probe_scene();
    std::vector<std::string> notes;
    const auto textures = assets::load_textures(scene.textures, ".", notes);
    render::Renderer renderer(ctx, scene, textures,
                              {.extent = extent, .msaa = 1, .shader_dir = QS_TEST_SHADER_DIR});
    render::OffscreenTarget target(
        ctx, extent, [&](std::uint64_t tag, const std::uint8_t* rgba, VkExtent2D e) {
          std::vector<std::uint8_t> px(rgba, rgba + std::size_t(e.width) * e.height * 4);
          tags.push_back(tag);
          counts.push_back(count_bright(px, e));
          // The sphere's centre pixel in the frames where it sits on the left at (-1.5, 2, -10).
          if (tag % 2 == 0) {
            for (std::uint32_t x = 0; x < e.width / 2; ++x) {
              const std::uint8_t* p = &px[(std::size_t(e.height / 2) * e.width + x) * 4];
              centre_max = std::max(centre_max, std::min({p[0], p[1], p[2]}));
            }
          }
        });
    for (std::uint64_t f = 0; f < 7; ++f) {
      const float x = f % 2 == 0 ? -1.5f : 1.5f;
      renderer.render_frame(
          target, {.time = float(f), .skull_world = glm::translate(glm::mat4(1), {x, 2, -10}), .tag = f});
    }
    renderer.finish(target);
  }
  ASSERT_EQ(tags.size(), 7u);
  for (std::uint64_t f = 0; f < 7; ++f) {
    EXPECT_EQ(tags[f], f);
    const Counts& c = counts[f];
    if (f % 2 == 0) {
      EXPECT_GT(c.left, 100) << "frame " << f << ": the sphere at x = -1.5 must be on the left";
      EXPECT_LT(c.right, c.left / 10) << "frame " << f;
    } else {
      EXPECT_GT(c.right, 100) << "frame " << f << ": the sphere at x = +1.5 must be on the right";
      EXPECT_LT(c.left, c.right / 10) << "frame " << f;
    }
    EXPECT_GT(c.top, 20) << "frame " << f << ": the static sphere is missing from this frame slot";
  }
  EXPECT_GE(centre_max, 250) << "the camera-facing side of the sphere is not lit: back faces drawn?";
  EXPECT_EQ(ctx.validation_messages(), 0u);
}

// No code forces alpha to 255 any more: the readback itself must be opaque, in the background (clear
// colour alpha 1) and on the spheres (the shader writes 1.0), with and without the MSAA resolve.
class Opaque : public ::testing::TestWithParam<std::uint32_t> {};

TEST_P(Opaque, ReadbackAlphaIs255Everywhere) {
  gpu::Context ctx({.validate = true});
  const VkExtent2D extent{160, 120};
  std::size_t pixels = 0, translucent = 0, bright = 0;
  {
    render::Scene scene = probe_scene();
    std::vector<std::string> notes;
    const auto textures = assets::load_textures(scene.textures, ".", notes);
    render::Renderer renderer(ctx, scene, textures,
                              {.extent = extent, .msaa = GetParam(), .shader_dir = QS_TEST_SHADER_DIR});
    ASSERT_EQ(renderer.samples(), static_cast<VkSampleCountFlagBits>(GetParam()));
    render::OffscreenTarget target(ctx, extent, [&](std::uint64_t, const std::uint8_t* rgba, VkExtent2D e) {
      for (std::size_t i = 0; i < std::size_t(e.width) * e.height * 4; i += 4) {
        ++pixels;
        translucent += rgba[i + 3] != 255;
        bright += rgba[i] >= 200 && rgba[i + 1] >= 200 && rgba[i + 2] >= 200;
      }
    });
    renderer.render_frame(target, {.skull_world = glm::translate(glm::mat4(1), {-1.5f, 2, -10})});
    renderer.finish(target);
  }
  EXPECT_EQ(pixels, std::size_t(extent.width) * extent.height);
  EXPECT_GT(bright, 100u) << "the spheres are missing: only the background would be checked";
  EXPECT_EQ(translucent, 0u);
  EXPECT_EQ(ctx.validation_messages(), 0u);
}

INSTANTIATE_TEST_SUITE_P(Msaa, Opaque, ::testing::Values(1u, 4u));

}  // namespace
