#include "gpu/swapchain.h"

#include <algorithm>

namespace qs::gpu {

VkSurfaceFormatKHR choose_surface_format(const std::vector<VkSurfaceFormatKHR>& available) {
  // UNORM 8-bit first, BGRA before RGBA (what X11 and most desktops offer), sRGB non-linear colour space.
  for (VkFormat f : {VK_FORMAT_B8G8R8A8_UNORM, VK_FORMAT_R8G8B8A8_UNORM, VK_FORMAT_A8B8G8R8_UNORM_PACK32})
    for (const VkSurfaceFormatKHR& s : available)
      if (s.format == f && s.colorSpace == VK_COLOR_SPACE_SRGB_NONLINEAR_KHR) return s;
  throw Error("the window surface offers no 8-bit UNORM format (B8G8R8A8_UNORM or R8G8B8A8_UNORM)");
}

VkPresentModeKHR choose_present_mode(const std::vector<VkPresentModeKHR>& available, bool vsync) {
  auto has = [&](VkPresentModeKHR m) {
    return std::find(available.begin(), available.end(), m) != available.end();
  };
  if (!vsync) {
    if (has(VK_PRESENT_MODE_MAILBOX_KHR)) return VK_PRESENT_MODE_MAILBOX_KHR;
    if (has(VK_PRESENT_MODE_IMMEDIATE_KHR)) return VK_PRESENT_MODE_IMMEDIATE_KHR;
  }
  return VK_PRESENT_MODE_FIFO_KHR;  // always supported
}

const char* present_mode_name(VkPresentModeKHR m) {
  switch (m) {
    case VK_PRESENT_MODE_FIFO_KHR:
      return "FIFO";
    case VK_PRESENT_MODE_MAILBOX_KHR:
      return "MAILBOX";
    case VK_PRESENT_MODE_IMMEDIATE_KHR:
      return "IMMEDIATE";
    case VK_PRESENT_MODE_FIFO_RELAXED_KHR:
      return "FIFO_RELAXED";
    default:
      return "other";
  }
}

const char* format_name(VkFormat f) {
  switch (f) {
    case VK_FORMAT_B8G8R8A8_UNORM:
      return "B8G8R8A8_UNORM";
    case VK_FORMAT_R8G8B8A8_UNORM:
      return "R8G8B8A8_UNORM";
    case VK_FORMAT_A8B8G8R8_UNORM_PACK32:
      return "A8B8G8R8_UNORM";
    case VK_FORMAT_B8G8R8A8_SRGB:
      return "B8G8R8A8_SRGB";
    default:
      return "other";
  }
}

Swapchain::Swapchain(const Context& ctx, VkSurfaceKHR surface, VkExtent2D extent, const SwapchainOptions& o)
    : ctx_(ctx), surface_(surface), options_(o) {
  VkBool32 present = VK_FALSE;
  check(vkGetPhysicalDeviceSurfaceSupportKHR(ctx.physical(), ctx.queue_family(), surface, &present),
        "vkGetPhysicalDeviceSurfaceSupportKHR");
  if (!present) throw Error("the chosen Vulkan device cannot present to this window");
  std::uint32_t n = 0;
  check(vkGetPhysicalDeviceSurfaceFormatsKHR(ctx.physical(), surface, &n, nullptr),
        "vkGetPhysicalDeviceSurfaceFormatsKHR");
  std::vector<VkSurfaceFormatKHR> formats(n);
  check(vkGetPhysicalDeviceSurfaceFormatsKHR(ctx.physical(), surface, &n, formats.data()),
        "vkGetPhysicalDeviceSurfaceFormatsKHR");
  format_ = choose_surface_format(formats);
  VkFormatProperties fp{};
  vkGetPhysicalDeviceFormatProperties(ctx.physical(), format_.format, &fp);
  if (!(fp.optimalTilingFeatures & VK_FORMAT_FEATURE_BLIT_DST_BIT))
    throw Error(std::string("the swapchain format ") + format_name(format_.format) + " cannot be blitted to");
  check(vkGetPhysicalDeviceSurfacePresentModesKHR(ctx.physical(), surface, &n, nullptr),
        "vkGetPhysicalDeviceSurfacePresentModesKHR");
  std::vector<VkPresentModeKHR> modes(n);
  check(vkGetPhysicalDeviceSurfacePresentModesKHR(ctx.physical(), surface, &n, modes.data()),
        "vkGetPhysicalDeviceSurfacePresentModesKHR");
  present_mode_ = choose_present_mode(modes, o.vsync);

  const VkSemaphoreCreateInfo si{.sType = VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
  try {
    acquire_.resize(o.frames_in_flight, VK_NULL_HANDLE);
    for (VkSemaphore& s : acquire_)
      check(vkCreateSemaphore(ctx.device(), &si, nullptr, &s), "vkCreateSemaphore");
    create(extent, VK_NULL_HANDLE);
  } catch (...) {
    release();
    throw;
  }
}

Swapchain::~Swapchain() {
  release();
}

void Swapchain::release() {
  VkDevice dev = ctx_.device();
  vkDeviceWaitIdle(dev);
  destroy_images();
  if (swapchain_) vkDestroySwapchainKHR(dev, swapchain_, nullptr);
  swapchain_ = VK_NULL_HANDLE;
  for (VkSemaphore s : acquire_)
    if (s) vkDestroySemaphore(dev, s, nullptr);
  acquire_.clear();
}

void Swapchain::destroy_images() {
  VkDevice dev = ctx_.device();
  for (VkImageView v : views_) vkDestroyImageView(dev, v, nullptr);
  for (VkSemaphore s : finished_) vkDestroySemaphore(dev, s, nullptr);
  views_.clear();
  finished_.clear();
  images_.clear();
}

void Swapchain::create(VkExtent2D fb, VkSwapchainKHR old) {
  VkDevice dev = ctx_.device();
  VkSurfaceCapabilitiesKHR caps{};
  check(vkGetPhysicalDeviceSurfaceCapabilitiesKHR(ctx_.physical(), surface_, &caps),
        "vkGetPhysicalDeviceSurfaceCapabilitiesKHR");
  VkExtent2D e = caps.currentExtent;
  if (e.width == 0xFFFFFFFFu) {  // the surface lets the swapchain decide: use the framebuffer size
    e.width = std::clamp(fb.width, caps.minImageExtent.width, caps.maxImageExtent.width);
    e.height = std::clamp(fb.height, caps.minImageExtent.height, caps.maxImageExtent.height);
  }
  destroy_images();
  if (e.width == 0 || e.height == 0) {  // minimised
    if (old) vkDestroySwapchainKHR(dev, old, nullptr);
    swapchain_ = VK_NULL_HANDLE;
    extent_ = {0, 0};
    return;
  }
  // One more than the minimum so acquire rarely waits on the presentation engine.
  std::uint32_t count = caps.minImageCount + 1;
  if (caps.maxImageCount > 0) count = std::min(count, caps.maxImageCount);
  const VkImageUsageFlags usage = VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT |
                                  (caps.supportedUsageFlags & VK_IMAGE_USAGE_TRANSFER_SRC_BIT);
  if ((caps.supportedUsageFlags & (VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT)) !=
      (VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT))
    throw Error("the window surface does not allow TRANSFER_DST + COLOR_ATTACHMENT swapchain images");
  const VkCompositeAlphaFlagBitsKHR alpha = (caps.supportedCompositeAlpha & VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR)
                                                ? VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR
                                                : VK_COMPOSITE_ALPHA_INHERIT_BIT_KHR;
  VkSwapchainCreateInfoKHR ci{.sType = VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR,
                              .surface = surface_,
                              .minImageCount = count,
                              .imageFormat = format_.format,
                              .imageColorSpace = format_.colorSpace,
                              .imageExtent = e,
                              .imageArrayLayers = 1,
                              .imageUsage = usage,
                              .imageSharingMode = VK_SHARING_MODE_EXCLUSIVE,
                              .preTransform = caps.currentTransform,
                              .compositeAlpha = alpha,
                              .presentMode = present_mode_,
                              .clipped = VK_TRUE,
                              .oldSwapchain = old};
  VkSwapchainKHR sc = VK_NULL_HANDLE;
  const VkResult r = vkCreateSwapchainKHR(dev, &ci, nullptr, &sc);
  if (old) vkDestroySwapchainKHR(dev, old, nullptr);  // retired either way
  swapchain_ = VK_NULL_HANDLE;
  check(r, "vkCreateSwapchainKHR");
  swapchain_ = sc;
  extent_ = e;
  min_images_ = caps.minImageCount;
  std::uint32_t n = 0;
  check(vkGetSwapchainImagesKHR(dev, sc, &n, nullptr), "vkGetSwapchainImagesKHR");
  images_.resize(n);
  check(vkGetSwapchainImagesKHR(dev, sc, &n, images_.data()), "vkGetSwapchainImagesKHR");
  const VkSemaphoreCreateInfo si{.sType = VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
  for (VkImage img : images_) {
    VkImageViewCreateInfo vi{.sType = VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO,
                             .image = img,
                             .viewType = VK_IMAGE_VIEW_TYPE_2D,
                             .format = format_.format,
                             .subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1}};
    VkImageView v = VK_NULL_HANDLE;
    check(vkCreateImageView(dev, &vi, nullptr, &v), "vkCreateImageView");
    views_.push_back(v);
    VkSemaphore s = VK_NULL_HANDLE;
    check(vkCreateSemaphore(dev, &si, nullptr, &s), "vkCreateSemaphore");
    finished_.push_back(s);
  }
  image_index_ = 0;
}

bool Swapchain::recreate(VkExtent2D fb) {
  // Without VK_EXT_swapchain_maintenance1 (not in lavapipe 22.3) idling the device is the only simple way
  // to know the old images and present semaphores are no longer in use.
  check(vkDeviceWaitIdle(ctx_.device()), "vkDeviceWaitIdle");
  create(fb, swapchain_);
  ++recreations_;
  return valid();
}

SwapResult Swapchain::acquire(std::uint32_t slot) {
  if (!swapchain_) return SwapResult::kRecreate;
  const VkResult r = vkAcquireNextImageKHR(ctx_.device(), swapchain_, UINT64_MAX, acquire_[slot],
                                           VK_NULL_HANDLE, &image_index_);
  if (r == VK_ERROR_OUT_OF_DATE_KHR) return SwapResult::kRecreate;
  if (r == VK_SUBOPTIMAL_KHR)
    return SwapResult::kSuboptimal;  // acquired and signalled: use it, then recreate
  check(r, "vkAcquireNextImageKHR");
  return SwapResult::kOk;
}

SwapResult Swapchain::present() {
  VkSemaphore wait = finished_[image_index_];
  VkPresentInfoKHR pi{.sType = VK_STRUCTURE_TYPE_PRESENT_INFO_KHR,
                      .waitSemaphoreCount = 1,
                      .pWaitSemaphores = &wait,
                      .swapchainCount = 1,
                      .pSwapchains = &swapchain_,
                      .pImageIndices = &image_index_};
  const VkResult r = vkQueuePresentKHR(ctx_.queue(), &pi);
  if (r == VK_ERROR_OUT_OF_DATE_KHR) return SwapResult::kRecreate;
  if (r == VK_SUBOPTIMAL_KHR) return SwapResult::kSuboptimal;
  check(r, "vkQueuePresentKHR");
  return SwapResult::kOk;
}

}  // namespace qs::gpu
