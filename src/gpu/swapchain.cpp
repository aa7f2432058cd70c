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

Swapchain::Swapchain(const Context& ctx, VkSurfaceKHR surface, VkExtent2D extent, const SwapchainOptions& o)
    : ctx_(ctx), surface_(surface), options_(o) {
  VkBool32 present = VK_FALSE;
  VK_CHECK(vkGetPhysicalDeviceSurfaceSupportKHR(ctx.physical(), ctx.queue_family(), surface, &present));
  if (!present) throw Error("the chosen Vulkan device cannot present to this window");
  std::uint32_t n = 0;
  VK_CHECK(vkGetPhysicalDeviceSurfaceFormatsKHR(ctx.physical(), surface, &n, nullptr));
  std::vector<VkSurfaceFormatKHR> formats(n);
  VK_CHECK(vkGetPhysicalDeviceSurfaceFormatsKHR(ctx.physical(), surface, &n, formats.data()));
  format_ = choose_surface_format(formats);
  VkFormatProperties fp{};
  vkGetPhysicalDeviceFormatProperties(ctx.physical(), format_.format, &fp);
  if (!(fp.optimalTilingFeatures & VK_FORMAT_FEATURE_BLIT_DST_BIT))
    throw Error("the swapchain format " + format_name(format_.format) + " cannot be blitted to");
  VK_CHECK(vkGetPhysicalDeviceSurfacePresentModesKHR(ctx.physical(), surface, &n, nullptr));
  std::vector<VkPresentModeKHR> modes(n);
  VK_CHECK(vkGetPhysicalDeviceSurfacePresentModesKHR(ctx.physical(), surface, &n, modes.data()));
  present_mode_ = choose_present_mode(modes, o.vsync);
  for (std::uint32_t i = 0; i < o.frames_in_flight; ++i) acquire_.push_back(create_semaphore(ctx.device()));
  create(extent);
}

Swapchain::~Swapchain() {
  // The last frames may still wait on the semaphores or present the images.
  vkDeviceWaitIdle(ctx_.device());
}

namespace {
VkExtent2D choose_extent(const VkSurfaceCapabilitiesKHR& caps, VkExtent2D fb) {
  VkExtent2D e = caps.currentExtent;
  if (e.width == 0xFFFFFFFFu) {  // the surface lets the swapchain decide: use the framebuffer size
    e.width = std::clamp(fb.width, caps.minImageExtent.width, caps.maxImageExtent.width);
    e.height = std::clamp(fb.height, caps.minImageExtent.height, caps.maxImageExtent.height);
  }
  return e;
}
}  // namespace

void Swapchain::create(VkExtent2D fb) {
  const VkDevice dev = ctx_.device();
  VkSurfaceCapabilitiesKHR caps{};
  VK_CHECK(vkGetPhysicalDeviceSurfaceCapabilitiesKHR(ctx_.physical(), surface_, &caps));
  const VkExtent2D e = choose_extent(caps, fb);
  finished_.clear();
  views_.clear();
  images_.clear();
  // Passed as oldSwapchain, then retired (destroyed at the end of this function) either way.
  const UniqueSwapchain old = std::move(swapchain_);
  extent_ = {0, 0};
  if (e.width == 0 || e.height == 0) return;  // minimised
  const VkImageUsageFlags need = VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT;
  if ((caps.supportedUsageFlags & need) != need)
    throw Error("the window surface does not allow TRANSFER_DST + COLOR_ATTACHMENT swapchain images");
  // One more than the minimum so acquire rarely waits on the presentation engine.
  std::uint32_t count = caps.minImageCount + 1;
  if (caps.maxImageCount > 0) count = std::min(count, caps.maxImageCount);
  const VkSwapchainCreateInfoKHR ci{
      .sType = VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR,
      .surface = surface_,
      .minImageCount = count,
      .imageFormat = format_.format,
      .imageColorSpace = format_.colorSpace,
      .imageExtent = e,
      .imageArrayLayers = 1,
      .imageUsage = need | (caps.supportedUsageFlags & VK_IMAGE_USAGE_TRANSFER_SRC_BIT),
      .imageSharingMode = VK_SHARING_MODE_EXCLUSIVE,
      .preTransform = caps.currentTransform,
      .compositeAlpha = (caps.supportedCompositeAlpha & VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR)
                            ? VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR
                            : VK_COMPOSITE_ALPHA_INHERIT_BIT_KHR,
      .presentMode = present_mode_,
      .clipped = VK_TRUE,
      .oldSwapchain = old};
  VkSwapchainKHR sc = VK_NULL_HANDLE;
  VK_CHECK(vkCreateSwapchainKHR(dev, &ci, nullptr, &sc));
  swapchain_ = {dev, sc};
  extent_ = e;
  min_images_ = caps.minImageCount;
  create_views();
}

void Swapchain::create_views() {
  const VkDevice dev = ctx_.device();
  std::uint32_t n = 0;
  VK_CHECK(vkGetSwapchainImagesKHR(dev, swapchain_, &n, nullptr));
  images_.resize(n);
  VK_CHECK(vkGetSwapchainImagesKHR(dev, swapchain_, &n, images_.data()));
  for (VkImage img : images_) {
    const VkImageViewCreateInfo vi{.sType = VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO,
                                   .image = img,
                                   .viewType = VK_IMAGE_VIEW_TYPE_2D,
                                   .format = format_.format,
                                   .subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1}};
    VkImageView v = VK_NULL_HANDLE;
    VK_CHECK(vkCreateImageView(dev, &vi, nullptr, &v));
    views_.emplace_back(dev, v);
    finished_.push_back(create_semaphore(dev));
  }
  image_index_ = 0;
}

bool Swapchain::recreate(VkExtent2D fb) {
  // Without VK_EXT_swapchain_maintenance1 (not in lavapipe 22.3) idling the device is the only simple way
  // to know the old images and present semaphores are no longer in use.
  VK_CHECK(vkDeviceWaitIdle(ctx_.device()));
  create(fb);
  ++recreations_;
  return valid();
}

namespace {
// SUBOPTIMAL: the image was acquired (and its semaphore signalled) or presented; use it, then recreate.
SwapResult swap_result(VkResult r) {
  if (r == VK_ERROR_OUT_OF_DATE_KHR) return SwapResult::kRecreate;
  return r == VK_SUBOPTIMAL_KHR ? SwapResult::kSuboptimal : SwapResult::kOk;
}
}  // namespace

SwapResult Swapchain::acquire(std::uint32_t slot) {
  if (!swapchain_) return SwapResult::kRecreate;
  const VkResult r = VK_CHECK_ALLOW(vkAcquireNextImageKHR(ctx_.device(), swapchain_, UINT64_MAX,
                                                          acquire_[slot], VK_NULL_HANDLE, &image_index_),
                                    VK_ERROR_OUT_OF_DATE_KHR, VK_SUBOPTIMAL_KHR);
  return swap_result(r);
}

SwapResult Swapchain::present() {
  const VkPresentInfoKHR pi{.sType = VK_STRUCTURE_TYPE_PRESENT_INFO_KHR,
                            .waitSemaphoreCount = 1,
                            .pWaitSemaphores = finished_[image_index_].address(),
                            .swapchainCount = 1,
                            .pSwapchains = swapchain_.address(),
                            .pImageIndices = &image_index_};
  return swap_result(
      VK_CHECK_ALLOW(vkQueuePresentKHR(ctx_.queue(), &pi), VK_ERROR_OUT_OF_DATE_KHR, VK_SUBOPTIMAL_KHR));
}

}  // namespace qs::gpu
