// Instance, validation, device selection and the one queue: everything a renderer needs before it
// creates resources. Headless by construction: no surface or swapchain extension is requested here
// (the window target adds its own when it exists), and nothing here touches GLFW.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "gpu/allocator.h"
#include "gpu/handle.h"
#include "gpu/validation_allow.h"

namespace qs::gpu {

struct ContextOptions {
  bool validate = false;  // Khronos validation layer + synchronization validation + counting messenger
  // With validate: the layer's best-practices checks too, with the AMD, NVIDIA and IMG vendor checks
  // (VK_LAYER_ENABLES, unless the environment already sets it). Not Arm's: the 1.3.239 layer's Arm
  // check crashes on MSAA pipelines with dynamic rendering (Vulkan-ValidationLayers#6963).
  bool best_practices = false;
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

// What the messenger counted: messages that fail a run, and those kAllowedMessages let through.
struct ValidationTally {
  std::atomic<std::uint32_t> failing{0};
  std::array<std::atomic<std::uint32_t>, kAllowedMessages.size()> allowed{};
  std::atomic<bool> memory_priority{false};  // decides the kNoMemoryPriority entries
};

class Context {
 public:
  explicit Context(const ContextOptions& options);
  ~Context();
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
  // Device memory for every buffer and image made with this context (gpu/resources.h). Allocating
  // changes the allocator, not the context's Vulkan state, hence callable through a const Context.
  Allocator& allocator() const { return *allocator_; }
  // VK_EXT_memory_priority was found and enabled (the allocator then gives each block a priority).
  bool memory_priority() const { return memory_priority_; }

  bool validating() const { return messenger_ != VK_NULL_HANDLE; }
  // Validation warnings + errors seen so far, not counting the allow-listed ones (each one was printed
  // to stderr).
  std::uint32_t validation_messages() const { return tally_->failing.load(); }
  // The same counter, readable after the Context is gone (vkDestroyDevice/Instance can report leaks).
  std::shared_ptr<const std::atomic<std::uint32_t>> validation_counter() const {
    return {tally_, &tally_->failing};
  }
  // Every count, the allow-listed messages' included.
  std::shared_ptr<const ValidationTally> validation_tally() const { return tally_; }

 private:
  // Declared in creation order, so destroyed allocator (its blocks), device, messenger, instance; the
  // tally, which the messenger writes into, last.
  std::shared_ptr<ValidationTally> tally_ = std::make_shared<ValidationTally>();
  UniqueInstance instance_;
  UniqueMessenger messenger_;
  UniqueDevice device_;
  std::unique_ptr<Allocator> allocator_;
  bool memory_priority_ = false;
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
// "validation: allowed by the best-practices allow-list: <id> x<count>, ..." to `out` when any
// allow-listed message came (nothing otherwise).
void print_allowed(const ValidationTally& tally, std::FILE* out);
// Prints the list from list_devices (one device per line, '*' marks the one that would be chosen).
void print_devices(const std::vector<DeviceInfo>& devices, std::FILE* out);

}  // namespace qs::gpu
