// The static-layer cache: every object except the animated ones (floor, box, columns, spheres) drawn
// once into a saved colour + depth image pair, copied into each frame's attachments, and the animated
// objects drawn on top with the depth test against it. The renderer draws the static objects first and
// the animated ones last in both ways, and a copy is exact, so a cached frame has the bytes of a frame
// drawn in one pass. The cache is keyed by what changes those pixels from frame to frame (the pass data
// but its time, the filter, and the compare grid's cell count); a new size or sample count
// (Renderer::reconfigure, also on every swapchain change) makes a new StaticLayer, a new scene or device a
// new Renderer.
#pragma once

#include <array>
#include <cstdint>
#include <optional>

#include "gpu/image_ops.h"
#include "gpu/resources.h"
#include "render/gpu_types.h"

namespace qs::render {

// How a frame was drawn (Renderer::last_path).
enum class FramePath {
  kDirect,   // every object in one pass, the cache untouched (--no-static-cache, or the camera moving)
  kRebuilt,  // the static objects into the cache first, then as kCached
  kCached,   // the cache copied into the attachments, only the animated objects drawn
};

// What the static pixels depend on besides the scene (fixed for a renderer's lifetime). The scene
// shaders do not read pass.time, so it is left out: an animation with a still camera stays cached.
struct StaticKey {
  GpuPass pass{};
  bool trilinear = false;
  std::uint32_t cells = 0;                   // compare grid cells (0: one view of the whole image)
  std::array<std::uint32_t, 4> grid_area{};  // FrameInput::grid_area (x, y, width, height) with cells
  bool operator==(const StaticKey& o) const;
};

class StaticLayer {
 public:
  // Colour (kColorFormat) and depth (`depth_format`, the renderer's) images of `extent` with `samples`
  // samples; the cache starts invalid.
  StaticLayer(const gpu::Context& ctx, VkExtent2D extent, VkSampleCountFlagBits samples,
              VkFormat depth_format);

  // The path for a frame with `key`: kCached when the saved images were drawn with this key; kDirect
  // when the key also differs from the previous frame's (a moving camera would rebuild every frame for
  // nothing); else kRebuilt. The first frame rebuilds.
  FramePath choose(const StaticKey& key) const;
  // The frame chosen for `key` was submitted (only then: a frame that failed to record or submit drew
  // nothing): a kRebuilt frame makes the saved images valid for `key`.
  void submitted(const StaticKey& key, FramePath path);

  // Around the pass that draws the static objects into color()/depth() (clear, store):
  // begin_draw makes them attachments (the contents are discarded, earlier frames' copies from them
  // done first); end_draw makes them copy sources for copy_into in this and later frames.
  void begin_draw(VkCommandBuffer cmd) const;
  void end_draw(VkCommandBuffer cmd) const;
  // Copies the saved images into a frame's colour and depth attachments (same size and samples),
  // which may hold anything from earlier frames, and leaves them in COLOR_ATTACHMENT_OPTIMAL and
  // DEPTH_ATTACHMENT_OPTIMAL for a pass that loads them.
  void copy_into(VkCommandBuffer cmd, VkImage color, VkImage depth) const;

  const gpu::Image& color() const { return color_; }
  const gpu::Image& depth() const { return depth_; }

 private:
  gpu::Image color_, depth_;
  std::optional<StaticKey> cached_;  // the key the saved images were drawn with
  std::optional<StaticKey> last_;    // the previous frame's key
};

// Every way a frame attachment is written in a frame (copied into, rendered to, resolved into): the
// "from" side of the transition that starts the next frame's use of it (its contents discarded).
inline constexpr gpu::ImageUse kFrameColorWrites{
    VK_IMAGE_LAYOUT_UNDEFINED,
    VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
    VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_TRANSFER_WRITE_BIT};
inline constexpr gpu::ImageUse kFrameDepthWrites{
    VK_IMAGE_LAYOUT_UNDEFINED,
    VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT |
        VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
    VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_TRANSFER_WRITE_BIT};

}  // namespace qs::render
