// Names of Vulkan values through vulkan.hpp's generated vk::to_string (the only file that includes
// vulkan.hpp: it costs seconds to compile), and the VK_CHECK failure path.
#include "gpu/vk.h"

#include <cctype>
#include <string_view>

#define VULKAN_HPP_NO_EXCEPTIONS
#define VULKAN_HPP_NO_SMART_HANDLE
#define VULKAN_HPP_NO_STRUCT_CONSTRUCTORS
#include <vulkan/vulkan.hpp>

namespace qs::gpu {

std::string result_name(VkResult r) {
  // vk::to_string drops the prefix and camel-cases ("ErrorOutOfDateKHR"); messages and the spec use
  // the C name, which is that with an underscore before each capital that follows a lower-case letter
  // or digit, upper-cased, after "VK_". Unknown values come back as "invalid ( 0x... )".
  const std::string camel = vk::to_string(static_cast<vk::Result>(r));
  if (camel.empty() || !std::isupper(static_cast<unsigned char>(camel[0])))
    return "VkResult " + std::to_string(static_cast<int>(r));
  std::string c = "VK_";
  for (std::size_t i = 0; i < camel.size(); ++i) {
    const unsigned char ch = static_cast<unsigned char>(camel[i]);
    const unsigned char prev = i ? static_cast<unsigned char>(camel[i - 1]) : 0;
    if (i && std::isupper(ch) && (std::islower(prev) || std::isdigit(prev))) c += '_';
    c += static_cast<char>(std::toupper(ch));
  }
  return c;
}

std::string format_name(VkFormat f) {
  return vk::to_string(static_cast<vk::Format>(f));
}

std::string device_type_name(VkPhysicalDeviceType t) {
  return vk::to_string(static_cast<vk::PhysicalDeviceType>(t));
}

std::string present_mode_name(VkPresentModeKHR m) {
  return vk::to_string(static_cast<vk::PresentModeKHR>(m));
}

namespace {
// This file's path as the compiler saw it, minus "src/gpu/vk.cpp": the source tree's root, which is
// cut from the file names in messages (they come out the same for every build directory).
std::string_view source_root() {
  constexpr std::string_view self = SourceLocation::current().file;
  constexpr std::string_view tail = "src/gpu/vk.cpp";
  return self.ends_with(tail) ? self.substr(0, self.size() - tail.size()) : std::string_view{};
}
}  // namespace

void throw_failed(VkResult r, const char* call, SourceLocation where) {
  std::string_view file = where.file;
  if (file.starts_with(source_root())) file.remove_prefix(source_root().size());
  throw Error(std::string(call) + " failed: " + result_name(r) + " (" + std::string(file) + ":" +
                  std::to_string(where.line) + ")",
              r);
}

}  // namespace qs::gpu
