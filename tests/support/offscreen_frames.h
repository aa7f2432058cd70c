// Offscreen rendering for the GPU suites (tests/render): a scene's frames drawn by one render::Renderer
// into a render::OffscreenTarget, each frame's RGBA bytes by its tag; the pixel box the tests compare
// inside; and where the clip flies the skull close to the camera. Needs qs_render and qs_assets.
#pragma once

#include <glm/ext/matrix_transform.hpp>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "assets/textures.h"
#include "gpu/context.h"
#include "render/offscreen_target.h"
#include "render/renderer.h"

namespace qs::test {

// Draws `frames` in order through one renderer of `extent` (the scene's textures from `texture_dir`, the
// shaders from `shader_dir`) and returns each frame's RGBA bytes at its tag (tags 0 to frames.size() - 1).
inline std::vector<std::vector<std::uint8_t>> render_frames(gpu::Context& ctx, const render::Scene& scene,
                                                            VkExtent2D extent,
                                                            std::span<const render::FrameInput> frames,
                                                            const std::string& texture_dir,
                                                            const std::string& shader_dir) {
  std::vector<std::vector<std::uint8_t>> out(frames.size());
  std::vector<std::string> notes;
  const auto textures = assets::load_textures(scene.textures, texture_dir, notes);
  render::Renderer renderer(ctx, scene, textures, {.extent = extent, .shader_dir = shader_dir});
  render::OffscreenTarget target(ctx, extent, [&](std::uint64_t tag, const std::uint8_t* rgba, VkExtent2D e) {
    out.at(tag).assign(rgba, rgba + std::size_t(e.width) * e.height * 4);
  });
  for (const render::FrameInput& in : frames) renderer.render_frame(target, in);
  renderer.finish(target);
  return out;
}

// Where the clip flies the skull close to the camera (its 0.25 scale), in the middle of the picture: a
// model in the skull's place drawn large.
inline glm::mat4 near_skull_world() {
  return glm::scale(glm::translate(glm::mat4(1.0f), {0.0f, 2.0f, -9.0f}), glm::vec3(0.25f));
}

// A pixel box grown point by point (empty until the first add).
struct PixelBox {
  int x0 = 1 << 30, y0 = 1 << 30, x1 = -1, y1 = -1;
  void add(int x, int y) {
    x0 = std::min(x0, x), y0 = std::min(y0, y), x1 = std::max(x1, x), y1 = std::max(y1, y);
  }
  bool contains(int x, int y) const { return x >= x0 && x <= x1 && y >= y0 && y <= y1; }
};

}  // namespace qs::test
