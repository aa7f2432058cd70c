// Instance, validation, device selection and the one queue: everything a renderer needs before it
// creates resources. Headless by construction: no surface or swapchain extension is requested here
// (the window target adds its own when it exists), and nothing here touches GLFW.
#pragma once

#include <atomic>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "gpu/handle.h"

namespace qs::gpu {

struct ContextOptions {
  bool validate = false;  // Khronos validation layer + synchronization validation + counting messenger
  int device_index =
      -1;  // -1: pick the best suitable device; N: use device N (as numbered by --list-devices)
  std::vector<const char*> instance_extensions;  // extra ones (the window target's surface extensions)
  std::vector<const char*> device_extensions;    // extra ones (the window's VK_KHR_swapchain)
};

// One entry of the device list: what it is and why it was (not) chosen.
struct DeviceInfo {
  int index = 0;
  std::string name;
  std::string type;         // vk::to_string's: "DiscreteGpu", "Cpu", ...
  std::string api_version;  // "1.3.230"
  std::string driver;       // "llvmpipe: Mesa 22.3.6 (LLVM 15.0.6)"
  bool suitable = false;
  std::string reason;  // why it is unsuitable, or "" when suitable
  bool chosen = false;
};

class Context {
 public:
  explicit Context(const ContextOptions& options);
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  VkInstance instance() const { return instance_; }
  VkPhysicalDevice physical() const { return physical_; }
  VkDevice device() const { return device_; }
  VkQueue queue() const { return queue_; }
  std::uint32_t queue_family() const { return queue_family_; }
  const VkPhysicalDeviceProperties& properties() const { return props_; }
  const VkPhysicalDeviceFeatures& features() const { return features_; }
  const std::vector<DeviceInfo>& devices() const { return devices_; }
  const DeviceInfo& chosen() const { return devices_[chosen_]; }
  // A file-name-safe id of driver + version, e.g. "lvp-mesa22.3.6-llvm15": goldens are stored per key.
  const std::string& driver_key() const { return driver_key_; }
  // Highest sample count <= wanted that colour and depth attachments both support (1 and 4 on lavapipe).
  VkSampleCountFlagBits clamp_samples(std::uint32_t wanted) const;

  bool validating() const { return messenger_ != VK_NULL_HANDLE; }
  // Validation warnings + errors seen so far (each one was printed to stderr).
  std::uint32_t validation_messages() const { return counter_->load(); }
  // The same counter, readable after the Context is gone (vkDestroyDevice/Instance can report leaks).
  std::shared_ptr<const std::atomic<std::uint32_t>> validation_counter() const { return counter_; }

 private:
  // Declared in creation order, so destroyed device, messenger, instance; the counter, which the
  // messenger writes into, last.
  std::shared_ptr<std::atomic<std::uint32_t>> counter_ = std::make_shared<std::atomic<std::uint32_t>>(0);
  UniqueInstance instance_;
  UniqueMessenger messenger_;
  UniqueDevice device_;
  VkPhysicalDevice physical_ = VK_NULL_HANDLE;
  VkQueue queue_ = VK_NULL_HANDLE;
  std::uint32_t queue_family_ = 0;
  VkPhysicalDeviceProperties props_{};
  VkPhysicalDeviceFeatures features_{};
  std::vector<DeviceInfo> devices_;
  std::size_t chosen_ = 0;
  std::string driver_key_;
};

// Lists every device with the reason it can or cannot be used, without creating a logical device.
// Throws NoDeviceError when there is no Vulkan driver at all.
std::vector<DeviceInfo> list_devices(int device_index = -1);
// Prints the list from list_devices (one device per line, '*' marks the one that would be chosen).
void print_devices(const std::vector<DeviceInfo>& devices, std::FILE* out);

}  // namespace qs::gpu
