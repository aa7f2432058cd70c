// Vulkan include, error types and VK_CHECK, the one way every gpu/render file checks a VkResult.
#pragma once

#include <initializer_list>
#include <stdexcept>
#include <string>

#include <vulkan/vulkan.h>

// Vulkan structs are filled with C++20 designated initializers; the fields left out are meant to be
// zero (that is the point of the style), so GCC's -Wmissing-field-initializers is only noise in every
// file that includes this header.
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"

namespace qs::gpu {

// Any failed Vulkan call (then result() is its VkResult), or a Vulkan-side precondition that does not
// hold (result() is VK_SUCCESS).
struct Error : std::runtime_error {
  explicit Error(const std::string& what, VkResult result = VK_SUCCESS)
      : std::runtime_error(what), result_(result) {}
  VkResult result() const { return result_; }

 private:
  VkResult result_;
};

// No Vulkan loader/driver, or no device that can run the renderer. The app maps this to exit code 3;
// what() is one sentence that says what to install.
struct NoDeviceError : std::runtime_error {
  using std::runtime_error::runtime_error;
};
// --device N names no device at all (N >= the number of devices): a usage error (exit 2), not a
// missing driver.
struct NoSuchDeviceError : NoDeviceError {
  using NoDeviceError::NoDeviceError;
};

// The C spelling of a VkResult ("VK_ERROR_OUT_OF_DEVICE_MEMORY"), or "VkResult -12345" for a value
// this Vulkan header does not know.
std::string result_name(VkResult r);
// vk::to_string's names: "B8G8R8A8Unorm", "DiscreteGpu" or "Cpu", "Fifo" or "Mailbox". The present
// mode's name lives as long as the process.
std::string format_name(VkFormat f);
std::string device_type_name(VkPhysicalDeviceType t);
std::string present_mode_name(VkPresentModeKHR m);

// Where a call is written. This is std::source_location's idea from the builtins behind it: clang 14
// (clang-tidy in CI) cannot compile libstdc++ 12's <source_location>. Used as a default argument,
// current() takes the location of the caller's call expression, as std::source_location::current() does.
struct SourceLocation {
  const char* file = "";
  unsigned line = 0;
  static constexpr SourceLocation current(const char* file = __builtin_FILE(),
                                          unsigned line = __builtin_LINE()) {
    return {file, line};
  }
};

// Throws Error("<call> failed: <result> (<file>:<line>)"); the file is relative to the source tree.
[[noreturn]] void throw_failed(VkResult r, const char* call, SourceLocation where);

// Throws unless r is VK_SUCCESS. Active in every build type. Use VK_CHECK, which supplies the call text.
inline void check(VkResult r, const char* call, SourceLocation where = SourceLocation::current()) {
  if (r != VK_SUCCESS) throw_failed(r, call, where);
}

// Returns r when it is VK_SUCCESS or one of `allowed`; throws as check() otherwise.
inline VkResult check_allow(VkResult r, const char* call, std::initializer_list<VkResult> allowed,
                            SourceLocation where = SourceLocation::current()) {
  if (r == VK_SUCCESS) return r;
  for (VkResult a : allowed)
    if (r == a) return r;
  throw_failed(r, call, where);
}

}  // namespace qs::gpu

// VK_CHECK(vkCreateBuffer(dev, &ci, nullptr, &b)): the failure message quotes the call as written and
// names the line it is on (niagara's idea, throwing instead of asserting).
#define VK_CHECK(call) ::qs::gpu::check((call), #call)
// VK_CHECK_ALLOW(vkAcquireNextImageKHR(...), VK_SUBOPTIMAL_KHR, VK_ERROR_OUT_OF_DATE_KHR): the same,
// but the listed results are outcomes the caller handles and are returned.
#define VK_CHECK_ALLOW(call, ...) ::qs::gpu::check_allow((call), #call, {__VA_ARGS__})
