#include "app/window/overlay.h"

#include <stdexcept>

#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_vulkan.h>

#include "gpu/resources.h"
#include "render/config.h"

namespace qs::app {

namespace {
void check_imgui_vk(VkResult r) {
  if (r != VK_SUCCESS) throw gpu::Error(std::string("ImGui Vulkan backend: ") + gpu::result_name(r));
}
}  // namespace

Overlay::Overlay(const gpu::Context& ctx, GLFWwindow* window, const gpu::Swapchain& swapchain)
    : ctx_(ctx), swapchain_(swapchain), format_(swapchain.format()) {
  VkDevice dev = ctx.device();
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // no imgui.ini dropped into the working directory
  ImGui::StyleColorsDark();
  ImGui::GetStyle().Alpha = 0.92f;
  try {
    // Chains to the demo's own GLFW callbacks, which were installed first.
    if (!ImGui_ImplGlfw_InitForVulkan(window, true)) throw std::runtime_error("ImGui GLFW backend failed");
    initialised_glfw_ = true;

    const VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1};  // the font atlas
    VkDescriptorPoolCreateInfo pi{.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO,
                                  .flags = VK_DESCRIPTOR_POOL_CREATE_FREE_DESCRIPTOR_SET_BIT,
                                  .maxSets = 1,
                                  .poolSizeCount = 1,
                                  .pPoolSizes = &size};
    gpu::check(vkCreateDescriptorPool(dev, &pi, nullptr, &pool_), "vkCreateDescriptorPool");

    // Load what the blit left, draw on top, hand the image to the presentation engine. The second
    // dependency also covers the hidden overlay screenshot hook, which copies the image afterwards.
    const VkAttachmentDescription att{.format = format_,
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
    gpu::check(vkCreateRenderPass(dev, &rpi, nullptr, &pass_), "vkCreateRenderPass");

    // ImGui's vertex/index buffers are a ring of ImageCount entries, advanced once per drawn frame: with
    // at least kFramesInFlight entries a ring entry is never rewritten while a frame still reads it.
    ImGui_ImplVulkan_InitInfo ii{};
    ii.Instance = ctx.instance();
    ii.PhysicalDevice = ctx.physical();
    ii.Device = dev;
    ii.QueueFamily = ctx.queue_family();
    ii.Queue = ctx.queue();
    ii.DescriptorPool = pool_;
    ii.MinImageCount = std::max(2u, swapchain.min_image_count());
    ii.ImageCount = std::max({ii.MinImageCount, render::kFramesInFlight, swapchain.image_count()});
    ii.MSAASamples = VK_SAMPLE_COUNT_1_BIT;
    ii.CheckVkResultFn = check_imgui_vk;
    if (!ImGui_ImplVulkan_Init(&ii, pass_)) throw std::runtime_error("ImGui Vulkan backend failed");
    initialised_vulkan_ = true;
    gpu::submit_now(ctx, [](VkCommandBuffer cmd) { ImGui_ImplVulkan_CreateFontsTexture(cmd); });
    ImGui_ImplVulkan_DestroyFontUploadObjects();
    create_framebuffers();
  } catch (...) {
    release();
    throw;
  }
}

Overlay::~Overlay() {
  release();
}

void Overlay::release() {
  VkDevice dev = ctx_.device();
  vkDeviceWaitIdle(dev);
  destroy_framebuffers();
  if (initialised_vulkan_) ImGui_ImplVulkan_Shutdown();
  if (initialised_glfw_) ImGui_ImplGlfw_Shutdown();
  initialised_vulkan_ = initialised_glfw_ = false;
  if (ImGui::GetCurrentContext()) ImGui::DestroyContext();
  if (pass_) vkDestroyRenderPass(dev, pass_, nullptr);
  if (pool_) vkDestroyDescriptorPool(dev, pool_, nullptr);
  pass_ = VK_NULL_HANDLE;
  pool_ = VK_NULL_HANDLE;
}

void Overlay::create_framebuffers() {
  const VkExtent2D e = swapchain_.extent();
  for (VkImageView v : swapchain_.views()) {
    VkFramebufferCreateInfo fi{.sType = VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO,
                               .renderPass = pass_,
                               .attachmentCount = 1,
                               .pAttachments = &v,
                               .width = e.width,
                               .height = e.height,
                               .layers = 1};
    VkFramebuffer fb = VK_NULL_HANDLE;
    gpu::check(vkCreateFramebuffer(ctx_.device(), &fi, nullptr, &fb), "vkCreateFramebuffer");
    framebuffers_.push_back(fb);
  }
}

void Overlay::destroy_framebuffers() {
  for (VkFramebuffer fb : framebuffers_) vkDestroyFramebuffer(ctx_.device(), fb, nullptr);
  framebuffers_.clear();
}

void Overlay::swapchain_changed() {
  if (swapchain_.format() != format_)
    throw gpu::Error("the swapchain format changed on recreation; the overlay cannot follow");
  destroy_framebuffers();
  create_framebuffers();
}

void Overlay::begin_frame() {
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
