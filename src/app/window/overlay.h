// Dear ImGui on the window: the GLFW + Vulkan backends (libimgui-dev 1.86, render-pass based), drawn
// into the swapchain image after the scene has been blitted there, so the renderer's colour image,
// the headless renders and the --screenshot PNGs never contain it.
#pragma once

#include <cstdint>
#include <vector>

#include "gpu/context.h"
#include "gpu/swapchain.h"

struct GLFWwindow;

namespace qs::app {

class Overlay {
 public:
  Overlay(const gpu::Context& ctx, GLFWwindow* window, const gpu::Swapchain& swapchain);
  ~Overlay();
  Overlay(const Overlay&) = delete;
  Overlay& operator=(const Overlay&) = delete;

  // After the swapchain was recreated (device idle): new framebuffers.
  void swapchain_changed();
  // Starts an ImGui frame; build widgets after it, then call end_frame().
  void begin_frame();
  // Finishes the frame's widgets (none when the overlay is hidden: then nothing is drawn).
  void end_frame();
  // Records the ImGui pass into swapchain image `image_index` (COLOR_ATTACHMENT_OPTIMAL in,
  // PRESENT_SRC_KHR out).
  void record(VkCommandBuffer cmd, std::uint32_t image_index);
  bool wants_mouse() const;
  bool wants_keyboard() const;

 private:
  void create_framebuffers();
  void destroy_framebuffers();
  void release();  // the destructor's work, also used by a failed constructor

  const gpu::Context& ctx_;
  const gpu::Swapchain& swapchain_;
  VkDescriptorPool pool_ = VK_NULL_HANDLE;
  VkRenderPass pass_ = VK_NULL_HANDLE;
  std::vector<VkFramebuffer> framebuffers_;
  VkFormat format_ = VK_FORMAT_UNDEFINED;
  bool initialised_glfw_ = false, initialised_vulkan_ = false;
};

}  // namespace qs::app
