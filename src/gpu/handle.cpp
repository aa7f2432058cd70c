#include "gpu/handle.h"

namespace qs::gpu {

void destroy_messenger(VkInstance instance, VkDebugUtilsMessengerEXT m, const VkAllocationCallbacks* a) {
  auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
      vkGetInstanceProcAddr(instance, "vkDestroyDebugUtilsMessengerEXT"));
  if (destroy) destroy(instance, m, a);
}

UniqueFence create_fence(VkDevice device, bool signalled) {
  const VkFenceCreateInfo ci{.sType = VK_STRUCTURE_TYPE_FENCE_CREATE_INFO,
                             .flags = signalled ? VkFenceCreateFlags(VK_FENCE_CREATE_SIGNALED_BIT) : 0u};
  VkFence f = VK_NULL_HANDLE;
  VK_CHECK(vkCreateFence(device, &ci, nullptr, &f));
  return {device, f};
}

UniqueSemaphore create_semaphore(VkDevice device) {
  const VkSemaphoreCreateInfo ci{.sType = VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
  VkSemaphore s = VK_NULL_HANDLE;
  VK_CHECK(vkCreateSemaphore(device, &ci, nullptr, &s));
  return {device, s};
}

UniqueCommandPool create_command_pool(VkDevice device, std::uint32_t queue_family,
                                      VkCommandPoolCreateFlags flags) {
  const VkCommandPoolCreateInfo ci{
      .sType = VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO, .flags = flags, .queueFamilyIndex = queue_family};
  VkCommandPool p = VK_NULL_HANDLE;
  VK_CHECK(vkCreateCommandPool(device, &ci, nullptr, &p));
  return {device, p};
}

}  // namespace qs::gpu
