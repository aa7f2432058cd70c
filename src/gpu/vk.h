// Vulkan include, error types and the one checking helper every gpu/render file uses.
#pragma once

#include <stdexcept>
#include <string>

#include <vulkan/vulkan.h>

// Vulkan structs are filled with C++20 designated initializers; the fields left out are meant to be
// zero (that is the point of the style), so GCC's -Wmissing-field-initializers is only noise in every
// file that includes this header.
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"

namespace qs::gpu {

// Any failed Vulkan call. what() names the call and the VkResult.
struct Error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// No Vulkan loader/driver, or no device that can run the renderer. The app maps this to exit code 3;
// what() is one sentence that says what to install.
struct NoDeviceError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

const char* result_name(VkResult r);

// Throws Error("<what>: VK_ERROR_...") unless r is VK_SUCCESS. Active in every build type.
inline void check(VkResult r, const char* what) {
  if (r != VK_SUCCESS) throw Error(std::string(what) + ": " + result_name(r));
}

}  // namespace qs::gpu
