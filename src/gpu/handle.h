// Owning, move-only Vulkan handles: gpu::Unique<Handle, Destroy> destroys its object with the function
// given (vkDestroyBuffer, vkFreeMemory, ...) when it goes out of scope or is assigned over. A class
// that holds them needs no release() and its constructor no catch: what was created before a throw is
// destroyed by the members' destructors, in reverse order of declaration. Whoever holds handles that
// the device may still be using waits for it (vkDeviceWaitIdle or a fence) before they go.
#pragma once

#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <utility>

#include "gpu/vk.h"

namespace qs::gpu {

namespace detail {
// The object a handle is destroyed through: the device (or instance) for child objects, none for the
// instance and the device themselves.
template <typename F>
struct DestroyTraits;
template <typename P, typename H>
struct DestroyTraits<void (*)(P, H, const VkAllocationCallbacks*)> {
  using Parent = P;
};
template <typename H>
struct DestroyTraits<void (*)(H, const VkAllocationCallbacks*)> {
  using Parent = std::nullptr_t;
};
}  // namespace detail

template <typename Handle, auto Destroy>
class Unique {
 public:
  using Parent = typename detail::DestroyTraits<decltype(Destroy)>::Parent;

  Unique() = default;
  Unique(Parent parent, Handle handle) : parent_(parent), handle_(handle) {}
  explicit Unique(Handle handle) requires std::is_same_v<Parent, std::nullptr_t> : handle_(handle) {}
  ~Unique() { reset(); }
  Unique(Unique&& o) noexcept : parent_(o.parent_), handle_(o.release()) {}
  Unique& operator=(Unique&& o) noexcept {
    if (this != &o) {
      reset();
      parent_ = o.parent_;
      handle_ = o.release();
    }
    return *this;
  }
  Unique(const Unique&) = delete;
  Unique& operator=(const Unique&) = delete;

  // Used where a VkXxx is expected (the handle stays owned here).
  operator Handle() const { return handle_; }
  Handle get() const { return handle_; }
  // For the Vulkan calls that take an array of handles (vkWaitForFences(dev, 1, f.address(), ...)).
  const Handle* address() const { return &handle_; }

  void reset() noexcept {
    if (handle_ == VK_NULL_HANDLE) return;
    if constexpr (std::is_same_v<Parent, std::nullptr_t>)
      Destroy(handle_, nullptr);
    else
      Destroy(parent_, handle_, nullptr);
    handle_ = VK_NULL_HANDLE;
  }
  // Gives up ownership without destroying.
  Handle release() noexcept { return std::exchange(handle_, VK_NULL_HANDLE); }

 private:
  Parent parent_{};
  Handle handle_ = VK_NULL_HANDLE;
};

// vkDestroyDebugUtilsMessengerEXT is an extension function the loader does not export: looked up.
void destroy_messenger(VkInstance instance, VkDebugUtilsMessengerEXT m, const VkAllocationCallbacks* a);

using UniqueInstance = Unique<VkInstance, vkDestroyInstance>;
using UniqueDevice = Unique<VkDevice, vkDestroyDevice>;
using UniqueMessenger = Unique<VkDebugUtilsMessengerEXT, destroy_messenger>;
using UniqueMemory = Unique<VkDeviceMemory, vkFreeMemory>;
using UniqueBuffer = Unique<VkBuffer, vkDestroyBuffer>;
using UniqueImage = Unique<VkImage, vkDestroyImage>;
using UniqueImageView = Unique<VkImageView, vkDestroyImageView>;
using UniqueBufferView = Unique<VkBufferView, vkDestroyBufferView>;
using UniqueSampler = Unique<VkSampler, vkDestroySampler>;
using UniqueCommandPool = Unique<VkCommandPool, vkDestroyCommandPool>;
using UniqueFence = Unique<VkFence, vkDestroyFence>;
using UniqueSemaphore = Unique<VkSemaphore, vkDestroySemaphore>;
using UniqueDescriptorPool = Unique<VkDescriptorPool, vkDestroyDescriptorPool>;
using UniqueDescriptorSetLayout = Unique<VkDescriptorSetLayout, vkDestroyDescriptorSetLayout>;
using UniquePipelineLayout = Unique<VkPipelineLayout, vkDestroyPipelineLayout>;
using UniquePipeline = Unique<VkPipeline, vkDestroyPipeline>;
using UniqueShaderModule = Unique<VkShaderModule, vkDestroyShaderModule>;
using UniqueSwapchain = Unique<VkSwapchainKHR, vkDestroySwapchainKHR>;
using UniqueRenderPass = Unique<VkRenderPass, vkDestroyRenderPass>;
using UniqueFramebuffer = Unique<VkFramebuffer, vkDestroyFramebuffer>;

// Creation helpers for the objects made in several places; each throws gpu::Error on failure.
UniqueFence create_fence(VkDevice device, bool signalled);
UniqueSemaphore create_semaphore(VkDevice device);
UniqueCommandPool create_command_pool(VkDevice device, std::uint32_t queue_family,
                                      VkCommandPoolCreateFlags flags);

}  // namespace qs::gpu
