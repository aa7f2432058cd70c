#include "app/window/window_gpu.h"

#include <cstdio>
#include <utility>

#include "app/window/window_app.h"

namespace qs::app {

namespace {

// Whether the chosen device's queue can present to `surface`. Checked here, before gpu::Swapchain would
// fail with the same fact, so that the error can say which option helps (see NoPresentError). A query
// that fails is left to gpu::Swapchain, whose VK_CHECK reports the call.
bool can_present(const gpu::Context& ctx, VkSurfaceKHR surface) {
  VkBool32 present = VK_FALSE;
  const VkResult r =
      vkGetPhysicalDeviceSurfaceSupportKHR(ctx.physical(), ctx.queue_family(), surface, &present);
  return r != VK_SUCCESS || present == VK_TRUE;
}

const char* path_name(render::FramePath p) {
  switch (p) {
    case render::FramePath::kCached:
      return "cached";
    case render::FramePath::kRebuilt:
      return "redrawn";
    case render::FramePath::kDirect:
      return "not cached";
  }
  return "";
}

}  // namespace

WindowGpu::WindowGpu(gpu::Context& ctx, GlfwWindow& win, SceneAssets& assets, render::RendererOptions ro,
                     bool vsync) {
  surface_.emplace(ctx.instance(), win.create_surface(ctx.instance()));
  if (!can_present(ctx, surface_->surface))
    throw NoPresentError("the chosen Vulkan device (" + ctx.chosen().name +
                         ") cannot present to this window");
  swapchain_ = std::make_unique<gpu::Swapchain>(
      ctx, surface_->surface, win.framebuffer_size(),
      gpu::SwapchainOptions{.vsync = vsync, .frames_in_flight = render::kFramesInFlight});
  std::fprintf(stderr, "window: swapchain %ux%u %s %s, %u images\n", swapchain_->extent().width,
               swapchain_->extent().height, gpu::format_name(swapchain_->format()).c_str(),
               gpu::present_mode_name(swapchain_->present_mode()).c_str(), swapchain_->image_count());
  if (swapchain_->valid()) ro.extent = swapchain_->extent();
  renderer_ = std::make_unique<render::Renderer>(ctx, assets.scene, assets.textures, ro);
  target_ = std::make_unique<render::WindowTarget>(ctx, *swapchain_);
  overlay_ = std::make_unique<Overlay>(ctx, win.handle(), *swapchain_);
  target_->set_overlay([this](VkCommandBuffer cmd, std::uint32_t image) { overlay_->record(cmd, image); });
}

WindowGpu::~WindowGpu() {
  // Everything that uses the device is idle and gone before the swapchain and the surface.
  if (renderer_ && target_) renderer_->finish(*target_);
  overlay_.reset();
  target_.reset();
  renderer_.reset();
  swapchain_.reset();
  surface_.reset();
}

std::optional<VkExtent2D> WindowGpu::recreate(VkExtent2D framebuffer, std::uint32_t msaa) {
  renderer_->finish(*target_);  // pending screenshots are written from the old buffers first
  if (!swapchain_->recreate(framebuffer)) return std::nullopt;  // 0x0: try again after the next event
  target_->swapchain_changed();
  overlay_->swapchain_changed();
  renderer_->reconfigure(*target_, swapchain_->extent(), msaa);
  const VkExtent2D e = swapchain_->extent();
  std::fprintf(stderr, "window: swapchain recreated %ux%u\n", e.width, e.height);
  return e;
}

bool WindowGpu::load_scene(const gpu::Context& ctx, const SceneCliOptions& so, std::uint32_t msaa,
                           std::shared_ptr<SkinPlayer>& skin, std::string& error) {
  SceneAssets next;
  try {
    next = load_scene_assets(so);
  } catch (const std::exception& e) {
    error = e.what();
    return false;
  }
  renderer_->finish(*target_);
  render::RendererOptions ro = renderer_options(so);
  ro.extent = renderer_->extent();
  ro.msaa = msaa;
  try {  // built before the old one goes: a renderer that cannot be made leaves the old scene drawing
    renderer_ = std::make_unique<render::Renderer>(ctx, std::move(next.scene), next.textures, ro);
  } catch (const std::exception& e) {
    error = e.what();
    return false;
  }
  skin = next.skin;
  return true;
}

void WindowGpu::fill_stats(WindowStats& s) const {
  s.cpu_ms = renderer_->last_cpu_seconds() * 1000.0;
  s.width = renderer_->extent().width;
  s.height = renderer_->extent().height;
  s.msaa = static_cast<std::uint32_t>(renderer_->samples());
  s.present_mode = gpu::present_mode_name(swapchain_->present_mode());
  s.frames = target_->presented();
  s.recreations = swapchain_->recreations();
  s.scene_path = path_name(renderer_->last_path());
}

}  // namespace qs::app
