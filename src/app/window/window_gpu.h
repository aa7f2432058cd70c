// Everything the window draws with, created and destroyed in the one order that works: the Vulkan
// surface, the swapchain, the renderer, the window target (present and capture) and the ImGui overlay,
// recreated together when the window's size changes.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include <vulkan/vulkan.h>

#include "app/core/scene_assets.h"
#include "app/core/window_state.h"
#include "app/window/glfw_window.h"
#include "app/window/overlay.h"
#include "gpu/context.h"
#include "gpu/swapchain.h"
#include "render/renderer.h"
#include "render/window_target.h"

namespace qs::app {

class WindowGpu {
 public:
  // Throws NoPresentError (window_app.h) when ctx's queue cannot present to the window's surface. `ro`'s
  // extent becomes the swapchain's; `vsync` picks FIFO, else MAILBOX / IMMEDIATE.
  WindowGpu(gpu::Context& ctx, GlfwWindow& win, SceneAssets& assets, render::RendererOptions ro, bool vsync);
  ~WindowGpu();  // the renderer's last frames finish before anything is destroyed
  WindowGpu(const WindowGpu&) = delete;
  WindowGpu& operator=(const WindowGpu&) = delete;

  // The swapchain is out of date or has no images (a 0x0 surface).
  bool needs_recreate() const { return target_->needs_recreate() || !swapchain_->valid(); }
  // For the framebuffer's size now (pending screenshots are written from the old buffers first) with
  // `msaa`: the new extent, or nullopt while the surface is 0x0 (the swapchain stays invalid).
  std::optional<VkExtent2D> recreate(VkExtent2D framebuffer, std::uint32_t msaa);
  // The scene `so` names (the Clips menu's twist clip brings its rig; another clip the start's model
  // back) in place of the renderer's: load_scene_assets, then the frames in flight finish (pending
  // screenshots are written) and a renderer for it replaces the old one at the current size and `msaa`,
  // the swapchain, target and overlay kept; `skin` becomes its skinned model's player (null: none).
  // False, with `error`, when the assets cannot be loaded or the new renderer cannot be made: the old
  // renderer keeps drawing the old scene.
  bool load_scene(const gpu::Context& ctx, const SceneCliOptions& so, std::uint32_t msaa,
                  std::shared_ptr<SkinPlayer>& skin, std::string& error);
  // The stats line's GPU facts: size, samples, present mode, frames, recreations, CPU time, scene path.
  void fill_stats(WindowStats& s) const;

  render::Renderer& renderer() { return *renderer_; }
  render::WindowTarget& target() { return *target_; }
  Overlay& overlay() { return *overlay_; }
  const gpu::Swapchain& swapchain() const { return *swapchain_; }

 private:
  // Owns the VkSurfaceKHR: destroyed after the swapchain, before the instance.
  struct Surface {
    Surface(VkInstance i, VkSurfaceKHR s) : instance(i), surface(s) {}
    ~Surface() { vkDestroySurfaceKHR(instance, surface, nullptr); }
    Surface(const Surface&) = delete;
    Surface& operator=(const Surface&) = delete;
    VkInstance instance;
    VkSurfaceKHR surface;
  };

  std::optional<Surface> surface_;
  std::unique_ptr<gpu::Swapchain> swapchain_;
  std::unique_ptr<render::Renderer> renderer_;
  std::unique_ptr<render::WindowTarget> target_;
  std::unique_ptr<Overlay> overlay_;
};

}  // namespace qs::app
