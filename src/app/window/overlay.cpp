#include "app/window/overlay.h"

#include <stdexcept>

#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_vulkan.h>

#include "gpu/resources.h"
#include "render/config.h"

namespace qs::app {

namespace {
void check_imgui_vk(VkResult r) {
  if (r != VK_SUCCESS) throw gpu::Error("ImGui Vulkan backend: " + gpu::result_name(r), r);
}

gpu::UniqueDescriptorPool create_font_pool(VkDevice dev) {
  const VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1};  // the font atlas
  const VkDescriptorPoolCreateInfo pi{.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO,
                                      .flags = VK_DESCRIPTOR_POOL_CREATE_FREE_DESCRIPTOR_SET_BIT,
                                      .maxSets = 1,
                                      .poolSizeCount = 1,
                                      .pPoolSizes = &size};
  VkDescriptorPool pool = VK_NULL_HANDLE;
  VK_CHECK(vkCreateDescriptorPool(dev, &pi, nullptr, &pool));
  return {dev, pool};
}

// Loads what the blit left, draws on top, hands the image to the presentation engine. The second
// dependency also covers the hidden overlay screenshot hook, which copies the image afterwards.
gpu::UniqueRenderPass create_render_pass(VkDevice dev, VkFormat format) {
  const VkAttachmentDescription att{.format = format,
                                    .samples = VK_SAMPLE_COUNT_1_BIT,
                                    .loadOp = VK_ATTACHMENT_LOAD_OP_LOAD,
                                    .storeOp = VK_ATTACHMENT_STORE_OP_STORE,
                                    .stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE,
                                    .stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE,
                                    .initialLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                                    .finalLayout = VK_IMAGE_LAYOUT_PRESENT_SRC_KHR};
  const VkAttachmentReference ref{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
  const VkSubpassDescription sub{.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS,
                                 .colorAttachmentCount = 1,
                                 .pColorAttachments = &ref};
  const VkSubpassDependency deps[] = {
      {.srcSubpass = VK_SUBPASS_EXTERNAL,
       .dstSubpass = 0,
       .srcStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT,
       .dstStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT,
       .srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT,
       .dstAccessMask = VK_ACCESS_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT},
      {.srcSubpass = 0,
       .dstSubpass = VK_SUBPASS_EXTERNAL,
       .srcStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT,
       .dstStageMask = VK_PIPELINE_STAGE_TRANSFER_BIT,
       .srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT,
       .dstAccessMask = VK_ACCESS_TRANSFER_READ_BIT}};
  const VkRenderPassCreateInfo rpi{.sType = VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO,
                                   .attachmentCount = 1,
                                   .pAttachments = &att,
                                   .subpassCount = 1,
                                   .pSubpasses = &sub,
                                   .dependencyCount = 2,
                                   .pDependencies = deps};
  VkRenderPass pass = VK_NULL_HANDLE;
  VK_CHECK(vkCreateRenderPass(dev, &rpi, nullptr, &pass));
  return {dev, pass};
}
}  // namespace

Overlay::ImGuiContextScope::ImGuiContextScope() {
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // no imgui.ini dropped into the working directory
  ImGui::StyleColorsDark();
  ImGui::GetStyle().Alpha = 0.92f;
}

Overlay::ImGuiContextScope::~ImGuiContextScope() {
  ImGui::DestroyContext();
}

Overlay::GlfwBackend::GlfwBackend(GLFWwindow* window) {
  // Chains to the demo's own GLFW callbacks, which were installed first.
  if (!ImGui_ImplGlfw_InitForVulkan(window, true)) throw std::runtime_error("ImGui GLFW backend failed");
}

Overlay::GlfwBackend::~GlfwBackend() {
  ImGui_ImplGlfw_Shutdown();
}

Overlay::VulkanBackend::VulkanBackend(const gpu::Context& ctx, const gpu::Swapchain& swapchain,
                                      VkDescriptorPool pool, VkRenderPass pass) {
  // ImGui's vertex/index buffers are a ring of ImageCount entries, advanced once per drawn frame: with
  // at least kFramesInFlight entries a ring entry is never rewritten while a frame still reads it.
  ImGui_ImplVulkan_InitInfo ii{};
  ii.Instance = ctx.instance();
  ii.PhysicalDevice = ctx.physical();
  ii.Device = ctx.device();
  ii.QueueFamily = ctx.queue_family();
  ii.Queue = ctx.queue();
  ii.DescriptorPool = pool;
  ii.MinImageCount = std::max(2u, swapchain.min_image_count());
  ii.ImageCount = std::max({ii.MinImageCount, render::kFramesInFlight, swapchain.image_count()});
  ii.MSAASamples = VK_SAMPLE_COUNT_1_BIT;
  ii.CheckVkResultFn = check_imgui_vk;
  if (!ImGui_ImplVulkan_Init(&ii, pass)) throw std::runtime_error("ImGui Vulkan backend failed");
}

Overlay::VulkanBackend::~VulkanBackend() {
  ImGui_ImplVulkan_Shutdown();  // also frees the font upload objects if the upload failed
}

Overlay::Overlay(const gpu::Context& ctx, GLFWwindow* window, const gpu::Swapchain& swapchain)
    : ctx_(ctx),
      window_(window),
      swapchain_(swapchain),
      format_(swapchain.format()),
      glfw_(window),
      pool_(create_font_pool(ctx.device())),
      pass_(create_render_pass(ctx.device(), format_)),
      vulkan_(ctx, swapchain, pool_, pass_) {
  gpu::submit_now(ctx, [](VkCommandBuffer cmd) { ImGui_ImplVulkan_CreateFontsTexture(cmd); });
  ImGui_ImplVulkan_DestroyFontUploadObjects();
  create_framebuffers();
}

Overlay::~Overlay() {
  vkDeviceWaitIdle(ctx_.device());
}

void Overlay::create_framebuffers() {
  framebuffers_.clear();
  const VkExtent2D e = swapchain_.extent();
  for (VkImageView v : swapchain_.views()) {
    const VkFramebufferCreateInfo fi{.sType = VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO,
                                     .renderPass = pass_,
                                     .attachmentCount = 1,
                                     .pAttachments = &v,
                                     .width = e.width,
                                     .height = e.height,
                                     .layers = 1};
    VkFramebuffer fb = VK_NULL_HANDLE;
    VK_CHECK(vkCreateFramebuffer(ctx_.device(), &fi, nullptr, &fb));
    framebuffers_.emplace_back(ctx_.device(), fb);
  }
}

void Overlay::swapchain_changed() {
  if (swapchain_.format() != format_)
    throw gpu::Error("the swapchain format changed on recreation; the overlay cannot follow");
  create_framebuffers();
}

void Overlay::begin_frame(std::span<const int> taps) {
  ImGuiIO& io = ImGui::GetIO();
  const int keys = IM_ARRAYSIZE(io.KeysDown);
  for (int k : tapped_)
    if (glfwGetKey(window_, k) != GLFW_PRESS) io.KeysDown[k] = false;
  tapped_.clear();
  for (int k : taps)
    if (k >= 0 && k < keys) {
      io.KeysDown[k] = true;
      tapped_.push_back(k);
    }
  // As the backend's key callback derives them (imgui_impl_glfw.cpp).
  io.KeyCtrl = io.KeysDown[GLFW_KEY_LEFT_CONTROL] || io.KeysDown[GLFW_KEY_RIGHT_CONTROL];
  io.KeyShift = io.KeysDown[GLFW_KEY_LEFT_SHIFT] || io.KeysDown[GLFW_KEY_RIGHT_SHIFT];
  io.KeyAlt = io.KeysDown[GLFW_KEY_LEFT_ALT] || io.KeysDown[GLFW_KEY_RIGHT_ALT];
  io.KeySuper = io.KeysDown[GLFW_KEY_LEFT_SUPER] || io.KeysDown[GLFW_KEY_RIGHT_SUPER];
  ImGui_ImplVulkan_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
}

void Overlay::end_frame() {
  ImGui::Render();
}

void Overlay::record(VkCommandBuffer cmd, std::uint32_t image_index) {
  const VkRenderPassBeginInfo bi{.sType = VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO,
                                 .renderPass = pass_,
                                 .framebuffer = framebuffers_.at(image_index),
                                 .renderArea = {{0, 0}, swapchain_.extent()}};
  vkCmdBeginRenderPass(cmd, &bi, VK_SUBPASS_CONTENTS_INLINE);
  ImDrawData* d = ImGui::GetDrawData();
  if (d && d->TotalVtxCount > 0) ImGui_ImplVulkan_RenderDrawData(d, cmd);
  vkCmdEndRenderPass(cmd);
}

bool Overlay::wants_mouse() const {
  return ImGui::GetIO().WantCaptureMouse;
}
bool Overlay::wants_keyboard() const {
  return ImGui::GetIO().WantCaptureKeyboard;
}

}  // namespace qs::app
