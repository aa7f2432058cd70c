// The window's swapchain: surface format and present mode choice, (re)creation with oldSwapchain, and
// the two semaphore sets done the way current validation layers want them: one acquire semaphore per
// frame in flight (reusable once that frame's fence has signalled) and one render-finished semaphore
// per swapchain image (reusable once that image is acquired again). The surface comes from the caller
// (GLFW lives in src/app); nothing here knows about windows.
#pragma once

#include <cstdint>
#include <vector>

#include "gpu/context.h"
#include "gpu/handle.h"

namespace qs::gpu {

struct SwapchainOptions {
  bool vsync = true;  // FIFO; false: MAILBOX, else IMMEDIATE, else FIFO
  std::uint32_t frames_in_flight = 3;
};

// What acquire()/present() found. kSuboptimal: it worked, but recreate soon. kRecreate: out of date,
// nothing was acquired (the semaphore is untouched) or presented.
enum class SwapResult { kOk, kSuboptimal, kRecreate };

class Swapchain {
 public:
  // `extent` is the window's framebuffer size, used when the surface leaves the size to us.
  Swapchain(const Context& ctx, VkSurfaceKHR surface, VkExtent2D extent, const SwapchainOptions& o);
  ~Swapchain();
  Swapchain(const Swapchain&) = delete;
  Swapchain& operator=(const Swapchain&) = delete;

  // Waits for the device to be idle, then replaces the swapchain (the old one is passed as
  // oldSwapchain and destroyed) and the per-image semaphores. Returns false when the surface is 0x0
  // (minimised): nothing is created then and the caller waits for events.
  bool recreate(VkExtent2D framebuffer_extent);

  // vkAcquireNextImageKHR with UINT64_MAX, signalling acquire_semaphore(slot).
  SwapResult acquire(std::uint32_t slot);
  // Presents image() waiting on its render-finished semaphore.
  SwapResult present();

  VkSwapchainKHR handle() const { return swapchain_; }
  bool valid() const { return swapchain_ != VK_NULL_HANDLE; }
  VkFormat format() const { return format_.format; }
  VkColorSpaceKHR color_space() const { return format_.colorSpace; }
  VkPresentModeKHR present_mode() const { return present_mode_; }
  VkExtent2D extent() const { return extent_; }
  std::uint32_t min_image_count() const { return min_images_; }
  std::uint32_t image_count() const { return static_cast<std::uint32_t>(images_.size()); }
  const std::vector<VkImage>& images() const { return images_; }
  const std::vector<UniqueImageView>& views() const { return views_; }
  std::uint32_t image_index() const { return image_index_; }  // the last acquired image
  VkImage image() const { return images_[image_index_]; }
  VkSemaphore acquire_semaphore(std::uint32_t slot) const { return acquire_[slot]; }
  VkSemaphore render_finished() const { return finished_[image_index_]; }
  std::uint64_t recreations() const { return recreations_; }

 private:
  // Replaces the swapchain (the current one is passed as oldSwapchain, then destroyed) and its views
  // and per-image semaphores; the device must be idle.
  void create(VkExtent2D framebuffer_extent);
  void create_views();

  const Context& ctx_;
  VkSurfaceKHR surface_;
  SwapchainOptions options_;
  VkSurfaceFormatKHR format_{};
  VkPresentModeKHR present_mode_ = VK_PRESENT_MODE_FIFO_KHR;
  VkExtent2D extent_{};
  std::uint32_t min_images_ = 0;
  std::vector<UniqueSemaphore> acquire_;  // per frame in flight
  UniqueSwapchain swapchain_;
  std::vector<VkImage> images_;  // owned by swapchain_
  std::vector<UniqueImageView> views_;
  std::vector<UniqueSemaphore> finished_;  // per swapchain image
  std::uint32_t image_index_ = 0;
  std::uint64_t recreations_ = 0;
};

// The colour format the renderer's UNORM image is blitted into without any conversion: a UNORM
// swapchain format (BGRA on X11 lavapipe; the blit swizzles). An SRGB one would re-encode the values
// and the window would no longer match the headless PNGs. Exposed for tests and logs.
VkSurfaceFormatKHR choose_surface_format(const std::vector<VkSurfaceFormatKHR>& available);
VkPresentModeKHR choose_present_mode(const std::vector<VkPresentModeKHR>& available, bool vsync);

}  // namespace qs::gpu
