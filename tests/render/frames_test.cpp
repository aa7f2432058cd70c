// Renders through the real Vulkan path (lavapipe) with validation + synchronization validation on:
// front faces are drawn and back faces culled, world -x is on the left, static objects are present in
// every frame slot (dirty counting), and readbacks come back in frame order with their own content.
#include <gtest/gtest.h>

#include <glm/ext/matrix_transform.hpp>

#include <cstring>
#include <filesystem>

#include "anim/clip.h"
#include "app/core/frame_bench.h"
#include "assets/image.h"
#include "assets/load_mesh.h"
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

// ---- Static-layer cache: the cached renderer must give the bytes of the one-pass renderer. ----

// The QuatDemo scene with the project's skull and textures (the anisotropic floor is what the cache
// saves, so the real textures are used).
struct DemoScene {
  render::Scene scene =
      render::make_quat_demo_scene(assets::load_mesh(QS_TEST_ASSET_DIR "/models/skull.glb"));
  std::vector<assets::Image> textures;
  anim::Clip clip = anim::default_clip();
  DemoScene() {
    std::vector<std::string> notes;
    textures = assets::load_textures(scene.textures, QS_TEST_ASSET_DIR "/textures", notes);
  }
};

struct Frame {
  float time = 0.0f;
  const render::Camera* camera = nullptr;  // nullptr: the scene's camera
  bool trilinear = false;
};

struct Rendered {
  std::vector<std::vector<std::uint8_t>> pixels;  // per frame, in order
  std::vector<render::FramePath> paths;
};

// Renders `frames` in order through one renderer (frames in flight, readback of every frame).
Rendered render_sequence(const gpu::Context& ctx, const DemoScene& d, const std::vector<Frame>& frames,
                         VkExtent2D extent, std::uint32_t msaa, bool cache) {
  Rendered out;
  out.pixels.resize(frames.size());
  render::Renderer renderer(
      ctx, d.scene, d.textures,
      {.extent = extent, .msaa = msaa, .shader_dir = QS_TEST_SHADER_DIR, .static_cache = cache});
  render::OffscreenTarget target(ctx, extent, [&](std::uint64_t tag, const std::uint8_t* rgba, VkExtent2D e) {
    out.pixels[tag].assign(rgba, rgba + std::size_t(e.width) * e.height * 4);
  });
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const Frame& f = frames[i];
    renderer.render_frame(target, {.time = f.time,
                                   .skull_world = anim::world_matrix(d.clip.sample(f.time)),
                                   .tag = i,
                                   .camera = f.camera,
                                   .trilinear = f.trilinear});
    out.paths.push_back(renderer.last_path());
  }
  renderer.finish(target);
  return out;
}

std::size_t differing_pixels(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b) {
  if (a.size() != b.size()) return std::max(a.size(), b.size()) / 4;
  std::size_t n = 0;
  for (std::size_t i = 0; i < a.size(); i += 4) n += std::memcmp(&a[i], &b[i], 4) != 0;
  return n;
}

void expect_same_frames(const Rendered& cached, const Rendered& direct) {
  ASSERT_EQ(cached.pixels.size(), direct.pixels.size());
  for (std::size_t i = 0; i < cached.pixels.size(); ++i) {
    ASSERT_FALSE(cached.pixels[i].empty()) << "frame " << i << " was not read back";
    EXPECT_EQ(differing_pixels(cached.pixels[i], direct.pixels[i]), 0u) << "frame " << i;
  }
}

using FramePath = render::FramePath;

// A whole `render --frames`-style sequence with the fixed camera over the loop (near, far, left and right
// skull): the static layer is drawn once, every later frame is cached, and every frame's bytes equal the
// one-pass renderer's; with 4x MSAA too (the multisampled images are cached, the resolve comes last).
class CachedSequence : public ::testing::TestWithParam<std::uint32_t> {};

TEST_P(CachedSequence, EveryFrameHasTheBytesOfTheUncachedRenderer) {
  gpu::Context ctx({.validate = true});
  const DemoScene d;
  std::vector<Frame> frames;
  for (int i = 0; i < 17; ++i) frames.push_back({.time = 0.5f * float(i)});
  const VkExtent2D extent{200, 150};
  const Rendered cached = render_sequence(ctx, d, frames, extent, GetParam(), true);
  const Rendered direct = render_sequence(ctx, d, frames, extent, GetParam(), false);
  expect_same_frames(cached, direct);
  EXPECT_EQ(cached.paths[0], FramePath::kRebuilt);
  for (std::size_t i = 1; i < frames.size(); ++i) EXPECT_EQ(cached.paths[i], FramePath::kCached) << i;
  for (FramePath p : direct.paths) EXPECT_EQ(p, FramePath::kDirect);
  // The skull moves: a cache that froze the whole frame would give equal frames.
  EXPECT_GT(differing_pixels(cached.pixels[0], cached.pixels[4]), 100u);
  EXPECT_EQ(ctx.validation_messages(), 0u);
}

INSTANTIATE_TEST_SUITE_P(Msaa, CachedSequence, ::testing::Values(1u, 4u));

// Camera changes invalidate the cache: a moving camera draws in one pass (no rebuild per frame), the
// first still frame rebuilds, a return to an older pose rebuilds again, and every frame matches the
// uncached renderer's bytes. Trilinear filtering is part of the key: it changes the picture while on,
// and the frame after it is switched off is the exact picture again.
TEST(StaticCache, CameraAndFilterChangesInvalidateTheCache) {
  gpu::Context ctx({.validate = true});
  const DemoScene d;
  render::Camera a = d.scene.camera, b = a, c = a;
  b.eye.x += 0.5f;
  c.eye.x += 1.0f;
  c.look = glm::normalize(glm::vec3(-0.05f, 0.0f, 1.0f));
  const std::vector<Frame> frames = {{0.0f, &a},        {0.5f, &a},       {1.0f, &b},       {1.5f, &c},
                                     {2.0f, &c},        {2.5f, &c},       {3.0f, &a},       {3.5f, &a},
                                     {4.0f, &a, true},  {4.5f, &a, true}, {5.0f, &a, true}, {5.5f, &a, false},
                                     {6.0f, &a, false}, {6.5f, nullptr}};
  const Rendered cached = render_sequence(ctx, d, frames, {200, 150}, 1, true);
  const Rendered direct = render_sequence(ctx, d, frames, {200, 150}, 1, false);
  expect_same_frames(cached, direct);
  const std::vector<FramePath> want = {
      FramePath::kRebuilt, FramePath::kCached, FramePath::kDirect,  FramePath::kDirect, FramePath::kRebuilt,
      FramePath::kCached,  FramePath::kDirect, FramePath::kRebuilt, FramePath::kDirect, FramePath::kRebuilt,
      FramePath::kCached,  FramePath::kDirect, FramePath::kRebuilt, FramePath::kCached};  // nullptr: a's pose
  EXPECT_EQ(cached.paths, want);
  // Same skull time would be needed to compare pictures across the filter switch: render it again.
  const std::vector<Frame> filters = {{4.0f, &a, false}, {4.0f, &a, true}, {4.0f, &a, false}};
  const Rendered f = render_sequence(ctx, d, filters, {200, 150}, 1, true);
  EXPECT_GT(differing_pixels(f.pixels[0], f.pixels[1]), 100u) << "trilinear gave the anisotropic picture";
  EXPECT_EQ(differing_pixels(f.pixels[0], f.pixels[2]), 0u);
  EXPECT_EQ(ctx.validation_messages(), 0u);
}

// Size and MSAA changes (Renderer::reconfigure, which the window calls on every swapchain change) start
// a new cache: the first frame after one rebuilds and has the bytes of a renderer made at that size.
TEST(StaticCache, ReconfigureRebuildsAtTheNewSizeAndSampleCount) {
  gpu::Context ctx({.validate = true});
  const DemoScene d;
  std::vector<std::uint8_t> got;
  std::vector<FramePath> paths;
  {
    render::Renderer renderer(ctx, d.scene, d.textures,
                              {.extent = {200, 150}, .shader_dir = QS_TEST_SHADER_DIR});
    render::OffscreenTarget small(ctx, {200, 150}, nullptr);
    for (int i = 0; i < 3; ++i) {
      renderer.render_frame(small, {.time = 1.0f, .skull_world = anim::world_matrix(d.clip.sample(1.0f))});
      paths.push_back(renderer.last_path());
    }
    renderer.reconfigure(small, {160, 120}, 4);
    render::OffscreenTarget big(ctx, {160, 120}, [&](std::uint64_t, const std::uint8_t* rgba, VkExtent2D e) {
      got.assign(rgba, rgba + std::size_t(e.width) * e.height * 4);
    });
    for (int i = 0; i < 2; ++i) {
      renderer.render_frame(big, {.time = 2.0f, .skull_world = anim::world_matrix(d.clip.sample(2.0f))});
      paths.push_back(renderer.last_path());
    }
    renderer.finish(big);
  }
  EXPECT_EQ(paths, (std::vector<FramePath>{FramePath::kRebuilt, FramePath::kCached, FramePath::kCached,
                                           FramePath::kRebuilt, FramePath::kCached}));
  const Rendered want = render_sequence(ctx, d, {{2.0f}}, {160, 120}, 4, false);
  EXPECT_EQ(differing_pixels(got, want.pixels[0]), 0u);
  EXPECT_EQ(ctx.validation_messages(), 0u);
}

// The bench's cases run interleaved under validation: every case has one figure per round, ratios to
// their baselines, the capture and encode cases write decodable PNGs, and the frame list covers the
// whole clip in every round.
TEST(FrameBench, EveryCaseRunsEveryRoundOverTheWholeClip) {
  gpu::Context ctx({.validate = true});
  const DemoScene d;
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "qs_frame_bench_test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const app::FrameBenchReport rep = app::run_frame_bench(
      ctx, d.scene, d.textures, d.clip, {.extent = {96, 72}, .shader_dir = QS_TEST_SHADER_DIR},
      {.chunk = 4, .rounds = 3, .dir = dir});
  ASSERT_EQ(rep.cases.size(), 5u);
  const std::vector<std::string> names = {"full", "cached", "readback", "capture", "encode"};
  for (std::size_t c = 0; c < names.size(); ++c) {
    const app::FrameBenchCase& k = rep.cases[c];
    EXPECT_EQ(k.name, names[c]);
    ASSERT_EQ(k.ms_per_frame.size(), 3u) << k.name;
    for (double ms : k.ms_per_frame) EXPECT_GT(ms, 0.0) << k.name;
    EXPECT_EQ(k.ratio.size(), c == 0 ? 0u : 3u) << k.name;
    EXPECT_EQ(k.baseline.empty(), c == 0) << k.name;
  }
  for (std::size_t k = 0; k < 3; ++k)
    EXPECT_DOUBLE_EQ(rep.cases[1].ratio[k], rep.cases[1].ms_per_frame[k] / rep.cases[0].ms_per_frame[k]);
  ASSERT_EQ(rep.times.size(), 12u);
  const float step = d.clip.duration() / 4;
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_LT(rep.times[k * 4], d.clip.start_time() + step) << "round " << k;
    EXPECT_GT(rep.times[k * 4 + 3], d.clip.end_time() - 2 * step) << "round " << k;
  }
  for (const char* f : {"capture_3.png", "encode_3.png"}) {
    const assets::Image img = assets::load_png(dir / f);
    EXPECT_EQ(img.width, 96u) << f;
  }
  std::filesystem::remove_all(dir);
  EXPECT_EQ(ctx.validation_messages(), 0u);
}

TEST(FrameBench, SpreadIsMedianMinMax) {
  const app::Spread odd = app::spread({5.0, 1.0, 3.0});
  EXPECT_EQ(odd.median, 3.0);
  EXPECT_EQ(odd.min, 1.0);
  EXPECT_EQ(odd.max, 5.0);
  EXPECT_EQ(app::spread({4.0, 1.0, 2.0, 10.0}).median, 3.0);
  EXPECT_EQ(app::spread({}).median, 0.0);
}

}  // namespace
