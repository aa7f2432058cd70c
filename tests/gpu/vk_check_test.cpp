// VK_CHECK through the product code: a real failure on lavapipe names the call as written in the
// source, the VkResult by its C name and the file:line it is on (found here by reading that source
// file); and result_name spells every VkResult of this machine's vulkan_core.h the way the header does.
#include <gtest/gtest.h>

#include <fstream>
#include <functional>
#include <regex>
#include <string>
#include <utility>
#include <vector>

#include "gpu/context.h"
#include "gpu/resources.h"

namespace {

using namespace qs;

// "src/gpu/resources.cpp:N" for the one line of that file that contains `needle`.
std::string source_line_of(const std::string& file, const std::string& needle) {
  std::ifstream in(std::string(QS_SOURCE_DIR) + "/" + file);
  EXPECT_TRUE(in) << file;
  std::string line;
  int n = 0, found = 0, count = 0;
  while (std::getline(in, line)) {
    ++n;
    if (line.find(needle) != std::string::npos) {
      found = n;
      ++count;
    }
  }
  EXPECT_EQ(count, 1) << needle << " in " << file;
  return file + ":" + std::to_string(found);
}

std::string error_of(const std::function<void()>& f, VkResult* result = nullptr) {
  try {
    f();
  } catch (const gpu::Error& e) {
    if (result) *result = e.result();
    return e.what();
  }
  return "(no gpu::Error thrown)";
}

TEST(VkCheck, BufferLargerThanTheDriverAllowsNamesCallResultAndLine) {
  // lavapipe refuses buffers over 4 GiB - 1 in vkCreateBuffer (gallium's 32-bit buffer sizes).
  // No validation: the request is valid usage, the validation layer would only add a warning.
  gpu::Context ctx({});
  VkResult result = VK_SUCCESS;
  const std::string what = error_of(
      [&] {
        gpu::create_buffer(ctx, VkDeviceSize(1) << 34, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                           VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT);
      },
      &result);
  EXPECT_EQ(result, VK_ERROR_OUT_OF_DEVICE_MEMORY);
  EXPECT_EQ(what, "vkCreateBuffer(dev, &ci, nullptr, &buffer) failed: VK_ERROR_OUT_OF_DEVICE_MEMORY (" +
                      source_line_of("src/gpu/resources.cpp", "VK_CHECK(vkCreateBuffer(") + ")");
}

TEST(VkCheck, AllowedResultsAreReturnedOthersThrow) {
  EXPECT_EQ(VK_CHECK_ALLOW(VK_SUBOPTIMAL_KHR, VK_SUBOPTIMAL_KHR), VK_SUBOPTIMAL_KHR);
  EXPECT_EQ(VK_CHECK_ALLOW(VK_SUCCESS, VK_SUBOPTIMAL_KHR), VK_SUCCESS);
  const int line = __LINE__ + 1;
  const std::string what = error_of([] { VK_CHECK_ALLOW(VK_ERROR_DEVICE_LOST, VK_SUBOPTIMAL_KHR); });
  EXPECT_EQ(what, "VK_ERROR_DEVICE_LOST failed: VK_ERROR_DEVICE_LOST (tests/gpu/vk_check_test.cpp:" +
                      std::to_string(line) + ")");
}

TEST(VkCheck, SuccessDoesNotThrow) {
  EXPECT_NO_THROW(VK_CHECK(VK_SUCCESS));
}

// Every "VK_NAME = number," inside `typedef enum VkResult { ... }` of the header (aliases, which are
// "VK_NAME = VK_OTHER," are skipped: they name the same value).
std::vector<std::pair<std::string, int>> header_results() {
  std::ifstream in(QS_VULKAN_CORE_H);
  EXPECT_TRUE(in) << QS_VULKAN_CORE_H;
  std::vector<std::pair<std::string, int>> out;
  const std::regex entry(R"(^\s*(VK_[A-Z0-9_]+)\s*=\s*(-?[0-9]+),?\s*$)");
  bool inside = false;
  for (std::string line; std::getline(in, line);) {
    if (line.find("typedef enum VkResult {") != std::string::npos) inside = true;
    if (!inside) continue;
    if (line.find("} VkResult;") != std::string::npos) break;
    std::smatch m;
    if (std::regex_match(line, m, entry)) out.emplace_back(m[1], std::stoi(m[2]));
  }
  return out;
}

TEST(ResultName, EveryHeaderResultHasItsCName) {
  const auto results = header_results();
  ASSERT_GT(results.size(), 30u);  // 1.3.239 has 45
  for (const auto& [name, value] : results) {
    // VK_EXT_full_screen_exclusive is Win32-only: vulkan.hpp names it only there, and no Linux driver
    // returns it. It gets the numbered fallback.
    if (name == "VK_ERROR_FULL_SCREEN_EXCLUSIVE_MODE_LOST_EXT")
      EXPECT_EQ(gpu::result_name(static_cast<VkResult>(value)), "VkResult " + std::to_string(value));
    else
      EXPECT_EQ(gpu::result_name(static_cast<VkResult>(value)), name);
  }
}

TEST(ResultName, UnknownValueIsNumbered) {
  EXPECT_EQ(gpu::result_name(static_cast<VkResult>(-12345)), "VkResult -12345");
}

TEST(FormatName, IsVulkanHppSpelling) {
  EXPECT_EQ(gpu::format_name(VK_FORMAT_B8G8R8A8_UNORM), "B8G8R8A8Unorm");
  EXPECT_EQ(gpu::format_name(VK_FORMAT_D32_SFLOAT), "D32Sfloat");
}

}  // namespace
