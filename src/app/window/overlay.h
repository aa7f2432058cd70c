// Dear ImGui on the window: the GLFW + Vulkan backends (libimgui-dev 1.86, render-pass based), drawn
// into the swapchain image after the scene has been blitted there, so the renderer's colour image,
// the headless renders and the --screenshot PNGs never contain it.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "gpu/context.h"
#include "gpu/handle.h"
#include "gpu/swapchain.h"

struct GLFWwindow;

namespace qs::app {

class Overlay {
 public:
  Overlay(const gpu::Context& ctx, GLFWwindow* window, const gpu::Swapchain& swapchain);
  ~Overlay();  // waits for the device: the last frames may still draw the overlay
  Overlay(const Overlay&) = delete;
  Overlay& operator=(const Overlay&) = delete;

  // After the swapchain was recreated (device idle): new framebuffers.
  void swapchain_changed();
  // Starts an ImGui frame; build widgets after it, then call end_frame(). `taps`: GLFW keys pressed and
  // released since the last frame (GlfwWindow::take_key_taps), shown to ImGui as down in this frame and
  // up in the next, so a text entry sees a quick Return or Esc.
  void begin_frame(std::span<const int> taps = {});
  // Finishes the frame's widgets (none when the overlay is hidden: then nothing is drawn).
  void end_frame();
  // Records the ImGui pass into swapchain image `image_index` (COLOR_ATTACHMENT_OPTIMAL in,
  // PRESENT_SRC_KHR out).
  void record(VkCommandBuffer cmd, std::uint32_t image_index);
  bool wants_mouse() const;
  bool wants_keyboard() const;

 private:
  // ImGui's context and its two backends, each shut down by its own destructor (members go in reverse
  // order: Vulkan backend, GLFW backend, context).
  struct ImGuiContextScope {
    ImGuiContextScope();
    ~ImGuiContextScope();
    ImGuiContextScope(const ImGuiContextScope&) = delete;
    ImGuiContextScope& operator=(const ImGuiContextScope&) = delete;
  };
  struct GlfwBackend {
    explicit GlfwBackend(GLFWwindow* window);
    ~GlfwBackend();
    GlfwBackend(const GlfwBackend&) = delete;
    GlfwBackend& operator=(const GlfwBackend&) = delete;
  };
  struct VulkanBackend {
    VulkanBackend(const gpu::Context& ctx, const gpu::Swapchain& swapchain, VkDescriptorPool pool,
                  VkRenderPass pass);
    ~VulkanBackend();
    VulkanBackend(const VulkanBackend&) = delete;
    VulkanBackend& operator=(const VulkanBackend&) = delete;
  };

  void create_framebuffers();

  const gpu::Context& ctx_;
  GLFWwindow* window_;
  const gpu::Swapchain& swapchain_;
  VkFormat format_ = VK_FORMAT_UNDEFINED;
  ImGuiContextScope context_;
  GlfwBackend glfw_;
  gpu::UniqueDescriptorPool pool_;
  gpu::UniqueRenderPass pass_;
  VulkanBackend vulkan_;
  std::vector<gpu::UniqueFramebuffer> framebuffers_;
  std::vector<int> tapped_;  // the keys begin_frame showed down for a tap: up again at the next frame
};

}  // namespace qs::app
