#include "gpu/context.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <optional>

namespace qs::gpu {
namespace {

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";
// AMD, NVIDIA and IMG, not Arm: see ContextOptions::best_practices.
constexpr const char* kVendorChecks =
    "VALIDATION_CHECK_ENABLE_VENDOR_SPECIFIC_AMD:VALIDATION_CHECK_ENABLE_VENDOR_SPECIFIC_NVIDIA:"
    "VALIDATION_CHECK_ENABLE_VENDOR_SPECIFIC_IMG";
constexpr const char* kInstallDriver =
    "no usable Vulkan driver was found: install one, e.g. `sudo apt install mesa-vulkan-drivers` "
    "(lavapipe renders on the CPU)";

std::string version_string(std::uint32_t v) {
  return std::to_string(VK_API_VERSION_MAJOR(v)) + "." + std::to_string(VK_API_VERSION_MINOR(v)) + "." +
         std::to_string(VK_API_VERSION_PATCH(v));
}

// Preference among suitable devices: real GPUs first, but a CPU device (lavapipe) is fine.
int type_score(VkPhysicalDeviceType t) {
  switch (t) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU:
      return 4;
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU:
      return 3;
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU:
      return 2;
    case VK_PHYSICAL_DEVICE_TYPE_CPU:
      return 1;
    default:
      return 0;
  }
}

// "Mesa 22.3.6 (LLVM 15.0.6)" + driver id -> "lvp-mesa22.3.6-llvm15". Words are lower-cased and glued
// to the version that follows them; LLVM keeps only its major version (minor LLVM updates don't move
// the output in practice, Mesa updates can).
std::string make_driver_key(const VkPhysicalDeviceDriverProperties& d) {
  std::string key;
  switch (d.driverID) {
    case VK_DRIVER_ID_MESA_LLVMPIPE:
      key = "lvp";
      break;
    case VK_DRIVER_ID_MESA_RADV:
      key = "radv";
      break;
    case VK_DRIVER_ID_INTEL_OPEN_SOURCE_MESA:
      key = "anv";
      break;
    case VK_DRIVER_ID_NVIDIA_PROPRIETARY:
      key = "nvidia";
      break;
    case VK_DRIVER_ID_AMD_PROPRIETARY:
      key = "amd";
      break;
    default:
      for (const char* c = d.driverName; *c; ++c)
        if (std::isalnum(static_cast<unsigned char>(*c))) key += static_cast<char>(std::tolower(*c));
      if (key.empty()) key = "driver" + std::to_string(static_cast<int>(d.driverID));
  }
  std::vector<std::string> words;
  std::string w;
  for (const char* c = d.driverInfo;; ++c) {
    const bool keep = *c && (std::isalnum(static_cast<unsigned char>(*c)) || *c == '.' || *c == '-');
    if (keep) {
      w += static_cast<char>(std::tolower(*c));
    } else if (!w.empty()) {
      words.push_back(w);
      w.clear();
    }
    if (!*c) break;
  }
  for (std::size_t i = 0; i < words.size(); ++i) {
    std::string part = words[i];
    const bool next_is_version =
        i + 1 < words.size() && std::isdigit(static_cast<unsigned char>(words[i + 1][0]));
    if (!std::isdigit(static_cast<unsigned char>(part[0])) && next_is_version) {
      std::string ver = words[++i];
      if (part == "llvm") ver = ver.substr(0, ver.find('.'));
      part += ver;
    }
    key += "-" + part;
  }
  return key;
}

struct Candidate {
  DeviceInfo info;
  VkPhysicalDevice device = VK_NULL_HANDLE;
  std::uint32_t queue_family = 0;
  int score = 0;
  std::string driver_key;
};

// Name, type, versions and driver of `pd`, and its score and driver key.
Candidate describe(VkPhysicalDevice pd, int index) {
  Candidate c;
  c.device = pd;
  c.info.index = index;
  // Driver properties are core only from Vulkan 1.2: ask for them only on devices that have it (chaining
  // the struct for an older device is invalid usage). Such devices are rejected anyway.
  VkPhysicalDeviceProperties base{};
  vkGetPhysicalDeviceProperties(pd, &base);
  VkPhysicalDeviceDriverProperties driver{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES};
  VkPhysicalDeviceProperties2 props{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2};
  if (base.apiVersion >= VK_API_VERSION_1_2) {
    props.pNext = &driver;
    vkGetPhysicalDeviceProperties2(pd, &props);
  } else {
    props.properties = base;
    std::snprintf(driver.driverName, sizeof driver.driverName, "unknown");
  }
  const VkPhysicalDeviceProperties& p = props.properties;
  c.info.name = p.deviceName;
  c.info.type = device_type_name(p.deviceType);
  c.info.api_version = version_string(p.apiVersion);
  c.info.driver = std::string(driver.driverName) + ": " + driver.driverInfo;
  c.score = type_score(p.deviceType);
  c.driver_key = make_driver_key(driver);
  return c;
}

// Why `pd` cannot run the renderer, or "" when it can (then `queue_family` is its graphics queue).
std::string why_unsuitable(VkPhysicalDevice pd, const DeviceInfo& info, std::uint32_t& queue_family) {
  VkPhysicalDeviceProperties p{};
  vkGetPhysicalDeviceProperties(pd, &p);
  if (p.apiVersion < VK_API_VERSION_1_3) return "Vulkan " + info.api_version + " < 1.3";

  VkPhysicalDeviceVulkan13Features f13{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
  VkPhysicalDeviceFeatures2 f{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, .pNext = &f13};
  vkGetPhysicalDeviceFeatures2(pd, &f);
  if (!f13.dynamicRendering) return "no dynamicRendering";
  if (!f13.synchronization2) return "no synchronization2";

  std::uint32_t n = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(pd, &n, nullptr);
  std::vector<VkQueueFamilyProperties> families(n);
  vkGetPhysicalDeviceQueueFamilyProperties(pd, &n, families.data());
  const auto graphics = std::find_if(families.begin(), families.end(), [](const VkQueueFamilyProperties& q) {
    return (q.queueFlags & VK_QUEUE_GRAPHICS_BIT) != 0;
  });
  if (graphics == families.end()) return "no graphics queue";
  queue_family = static_cast<std::uint32_t>(graphics - families.begin());

  VkFormatProperties fp{};
  vkGetPhysicalDeviceFormatProperties(pd, VK_FORMAT_R8G8B8A8_UNORM, &fp);
  const VkFormatFeatureFlags need_color = VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BIT |
                                          VK_FORMAT_FEATURE_TRANSFER_SRC_BIT |
                                          VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT;
  if ((fp.optimalTilingFeatures & need_color) != need_color)
    return "R8G8B8A8_UNORM cannot be rendered/read back";
  // No depth check: Vulkan guarantees one of X8_D24/D32 as a depth attachment; the renderer picks.
  return "";
}

Candidate evaluate(VkPhysicalDevice pd, int index) {
  Candidate c = describe(pd, index);
  c.info.reason = why_unsuitable(pd, c.info, c.queue_family);
  c.info.suitable = c.info.reason.empty();
  return c;
}

bool has_layer(const char* name) {
  std::uint32_t n = 0;
  vkEnumerateInstanceLayerProperties(&n, nullptr);
  std::vector<VkLayerProperties> layers(n);
  vkEnumerateInstanceLayerProperties(&n, layers.data());
  return std::any_of(layers.begin(), layers.end(),
                     [&](const VkLayerProperties& l) { return !std::strcmp(l.layerName, name); });
}

bool has_instance_extension(const char* layer, const char* name) {
  std::uint32_t n = 0;
  vkEnumerateInstanceExtensionProperties(layer, &n, nullptr);
  std::vector<VkExtensionProperties> exts(n);
  vkEnumerateInstanceExtensionProperties(layer, &n, exts.data());
  return std::any_of(exts.begin(), exts.end(),
                     [&](const VkExtensionProperties& e) { return !std::strcmp(e.extensionName, name); });
}

VKAPI_ATTR VkBool32 VKAPI_CALL on_message(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                          VkDebugUtilsMessageTypeFlagsEXT,
                                          const VkDebugUtilsMessengerCallbackDataEXT* data, void* user) {
  // Only warnings and errors are registered for, so every call is one counted message.
  auto* tally = static_cast<ValidationTally*>(user);
  const char* id = data->pMessageIdName ? data->pMessageIdName : "";
  if (const AllowedMessage* a = find_allowed(id, tally->memory_priority.load())) {
    tally->allowed[allowed_index(*a)].fetch_add(1);
    return VK_FALSE;  // summed up by print_allowed
  }
  tally->failing.fetch_add(1);
  std::fprintf(stderr, "validation %s: %s\n",
               severity >= VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT ? "error" : "warning",
               data->pMessage ? data->pMessage : "(no message)");
  return VK_FALSE;
}

UniqueInstance create_instance(const ContextOptions& o, const VkDebugUtilsMessengerCreateInfoEXT* messenger) {
  VkApplicationInfo app{.sType = VK_STRUCTURE_TYPE_APPLICATION_INFO,
                        .pApplicationName = "quatskull",
                        .applicationVersion = 1,
                        .pEngineName = "quatskull",
                        .engineVersion = 1,
                        .apiVersion = VK_API_VERSION_1_3};
  std::vector<const char*> exts = o.instance_extensions;
  std::vector<const char*> layers;
  // Synchronization validation is off by default in the layer; VK_EXT_layer_settings does not exist in
  // the 1.3.239 layer, so it is switched on through VkValidationFeaturesEXT.
  const VkValidationFeatureEnableEXT enables[] = {VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT,
                                                  VK_VALIDATION_FEATURE_ENABLE_BEST_PRACTICES_EXT};
  VkValidationFeaturesEXT features{.sType = VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT,
                                   .pNext = messenger,
                                   .enabledValidationFeatureCount = o.best_practices ? 2u : 1u,
                                   .pEnabledValidationFeatures = enables};
  // The vendor checks have no VkValidationFeatureEnableEXT: the 1.3.239 layer reads them from its
  // settings, of which VK_LAYER_ENABLES is the one a program can set before vkCreateInstance.
  if (o.validate && o.best_practices) setenv("VK_LAYER_ENABLES", kVendorChecks, 0);
  const void* next = nullptr;
  if (o.validate) {
    if (!has_layer(kValidationLayer))
      throw Error(
          "the Khronos validation layer (VK_LAYER_KHRONOS_validation) is not installed (sudo apt install "
          "vulkan-validationlayers)");
    layers.push_back(kValidationLayer);
    exts.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
    if (has_instance_extension(kValidationLayer, VK_EXT_VALIDATION_FEATURES_EXTENSION_NAME))
      exts.push_back(VK_EXT_VALIDATION_FEATURES_EXTENSION_NAME);
    next = &features;
  }
  VkInstanceCreateInfo ci{.sType = VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO,
                          .pNext = next,
                          .pApplicationInfo = &app,
                          .enabledLayerCount = static_cast<std::uint32_t>(layers.size()),
                          .ppEnabledLayerNames = layers.data(),
                          .enabledExtensionCount = static_cast<std::uint32_t>(exts.size()),
                          .ppEnabledExtensionNames = exts.data()};
  VkInstance instance = VK_NULL_HANDLE;
  if (VK_CHECK_ALLOW(vkCreateInstance(&ci, nullptr, &instance), VK_ERROR_INCOMPATIBLE_DRIVER,
                     VK_ERROR_INITIALIZATION_FAILED) != VK_SUCCESS)
    throw NoDeviceError(kInstallDriver);
  return UniqueInstance(instance);
}

std::vector<Candidate> evaluate_all(VkInstance instance) {
  std::uint32_t n = 0;
  if (VK_CHECK_ALLOW(vkEnumeratePhysicalDevices(instance, &n, nullptr), VK_ERROR_INITIALIZATION_FAILED) !=
          VK_SUCCESS ||
      n == 0)
    throw NoDeviceError(kInstallDriver);
  std::vector<VkPhysicalDevice> pds(n);
  VK_CHECK(vkEnumeratePhysicalDevices(instance, &n, pds.data()));
  std::vector<Candidate> out;
  for (std::uint32_t i = 0; i < n; ++i) out.push_back(evaluate(pds[i], static_cast<int>(i)));
  return out;
}

// Index into `all` of the device to use: the --device override if given, else the best suitable one;
// nullopt and `why` (a NoDeviceError message) when there is none.
std::optional<std::size_t> pick(std::vector<Candidate>& all, int wanted, std::string& why) {
  if (wanted >= 0) {
    const std::string dev = "Vulkan device " + std::to_string(wanted);
    if (all.empty()) {
      why = dev + " was asked for, but there is no Vulkan device";
    } else if (static_cast<std::size_t>(wanted) >= all.size()) {
      why = "there is no " + dev + ": devices are numbered 0 to " + std::to_string(all.size() - 1);
    } else if (Candidate& c = all[static_cast<std::size_t>(wanted)]; !c.info.suitable) {
      why = dev + " (" + c.info.name + ") cannot be used: " + c.info.reason;
    } else {
      c.info.chosen = true;
      return static_cast<std::size_t>(wanted);
    }
    return std::nullopt;
  }
  std::size_t best = all.size();
  for (std::size_t i = 0; i < all.size(); ++i)
    if (all[i].info.suitable && (best == all.size() || all[i].score > all[best].score)) best = i;
  if (best == all.size()) {
    std::string reasons;
    for (const Candidate& c : all)
      reasons += (reasons.empty() ? "" : "; ") + c.info.name + ": " + c.info.reason;
    why = "no Vulkan 1.3 device can run the renderer (" + reasons +
          "): install an up-to-date driver, e.g. `sudo apt install mesa-vulkan-drivers`";
    return std::nullopt;
  }
  all[best].info.chosen = true;
  return best;
}

std::size_t choose(std::vector<Candidate>& all, int wanted) {
  std::string why;
  const std::optional<std::size_t> i = pick(all, wanted, why);
  if (!i && wanted >= 0 && !all.empty() && static_cast<std::size_t>(wanted) >= all.size())
    throw NoSuchDeviceError(why);
  if (!i) throw NoDeviceError(why);
  return *i;
}

std::vector<DeviceInfo> infos(const std::vector<Candidate>& all) {
  std::vector<DeviceInfo> out;
  out.reserve(all.size());
  for (const Candidate& c : all) out.push_back(c.info);
  return out;
}

}  // namespace

namespace {
UniqueMessenger create_messenger(VkInstance instance, const VkDebugUtilsMessengerCreateInfoEXT& ci) {
  auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
      vkGetInstanceProcAddr(instance, "vkCreateDebugUtilsMessengerEXT"));
  if (!create) throw Error("vkCreateDebugUtilsMessengerEXT is not available");
  VkDebugUtilsMessengerEXT m = VK_NULL_HANDLE;
  VK_CHECK(create(instance, &ci, nullptr, &m));
  return {instance, m};
}

bool has_device_extension(VkPhysicalDevice pd, const char* name) {
  std::uint32_t n = 0;
  vkEnumerateDeviceExtensionProperties(pd, nullptr, &n, nullptr);
  std::vector<VkExtensionProperties> exts(n);
  vkEnumerateDeviceExtensionProperties(pd, nullptr, &n, exts.data());
  return std::any_of(exts.begin(), exts.end(),
                     [&](const VkExtensionProperties& e) { return !std::strcmp(e.extensionName, name); });
}

// VK_EXT_memory_priority with its feature: used when the device has it (NVIDIA does, lavapipe not).
bool supports_memory_priority(VkPhysicalDevice pd) {
  if (!has_device_extension(pd, VK_EXT_MEMORY_PRIORITY_EXTENSION_NAME)) return false;
  VkPhysicalDeviceMemoryPriorityFeaturesEXT mp{
      .sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_MEMORY_PRIORITY_FEATURES_EXT};
  VkPhysicalDeviceFeatures2 f{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, .pNext = &mp};
  vkGetPhysicalDeviceFeatures2(pd, &f);
  return mp.memoryPriority == VK_TRUE;
}

// One graphics queue; synchronization2 and dynamic rendering required, `features` enabled as given,
// memory priority when `memory_priority`.
UniqueDevice create_device(VkPhysicalDevice physical, std::uint32_t queue_family,
                           const VkPhysicalDeviceFeatures& features, std::vector<const char*> extensions,
                           bool memory_priority) {
  const float priority = 1.0f;
  const VkDeviceQueueCreateInfo qci{.sType = VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO,
                                    .queueFamilyIndex = queue_family,
                                    .queueCount = 1,
                                    .pQueuePriorities = &priority};
  VkPhysicalDeviceMemoryPriorityFeaturesEXT mp{
      .sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_MEMORY_PRIORITY_FEATURES_EXT, .memoryPriority = VK_TRUE};
  VkPhysicalDeviceVulkan13Features f13{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES,
                                       .pNext = memory_priority ? &mp : nullptr,
                                       .synchronization2 = VK_TRUE,
                                       .dynamicRendering = VK_TRUE};
  if (memory_priority) extensions.push_back(VK_EXT_MEMORY_PRIORITY_EXTENSION_NAME);
  const VkPhysicalDeviceFeatures2 f2{
      .sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, .pNext = &f13, .features = features};
  const VkDeviceCreateInfo dci{.sType = VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO,
                               .pNext = &f2,
                               .queueCreateInfoCount = 1,
                               .pQueueCreateInfos = &qci,
                               .enabledExtensionCount = static_cast<std::uint32_t>(extensions.size()),
                               .ppEnabledExtensionNames = extensions.data()};
  VkDevice device = VK_NULL_HANDLE;
  VK_CHECK(vkCreateDevice(physical, &dci, nullptr, &device));
  return UniqueDevice(device);
}
}  // namespace

Context::Context(const ContextOptions& o) {
  const VkDebugUtilsMessengerCreateInfoEXT mci{
      .sType = VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT,
      .messageSeverity =
          VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT,
      .messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                     VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                     VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT,
      .pfnUserCallback = on_message,
      .pUserData = tally_.get()};
  // Chained into the instance create info too, so vkCreateInstance/vkDestroyInstance are covered.
  instance_ = create_instance(o, o.validate ? &mci : nullptr);
  if (o.validate) messenger_ = create_messenger(instance_, mci);
  std::vector<Candidate> all = evaluate_all(instance_);
  chosen_ = choose(all, o.device_index);
  devices_ = infos(all);
  const Candidate& c = all[chosen_];
  physical_ = c.device;
  queue_family_ = c.queue_family;
  driver_key_ = c.driver_key;
  vkGetPhysicalDeviceProperties(physical_, &props_);
  VkPhysicalDeviceFeatures supported{};
  vkGetPhysicalDeviceFeatures(physical_, &supported);
  features_.samplerAnisotropy = supported.samplerAnisotropy;  // used when present, not required
  memory_priority_ = supports_memory_priority(physical_);
  tally_->memory_priority = memory_priority_;
  device_ = create_device(physical_, queue_family_, features_, o.device_extensions, memory_priority_);
  vkGetDeviceQueue(device_, queue_family_, 0, &queue_);
  allocator_ = std::make_unique<Allocator>(physical_, device_, memory_priority_);
}

Context::~Context() = default;

VkSampleCountFlagBits Context::clamp_samples(std::uint32_t wanted) const {
  const VkSampleCountFlags ok =
      props_.limits.framebufferColorSampleCounts & props_.limits.framebufferDepthSampleCounts;
  for (std::uint32_t s = 64; s > 1; s >>= 1)
    if (s <= wanted && (ok & s)) return static_cast<VkSampleCountFlagBits>(s);
  return VK_SAMPLE_COUNT_1_BIT;
}

std::vector<DeviceInfo> list_devices(int device_index) {
  const UniqueInstance instance = create_instance({}, nullptr);
  std::vector<Candidate> all = evaluate_all(instance);
  std::string why;
  pick(all, device_index, why);  // listing works when nothing is usable: the reasons are the point
  return infos(all);
}

void print_allowed(const ValidationTally& tally, std::FILE* out) {
  std::string list;
  for (std::size_t i = 0; i < kAllowedMessages.size(); ++i)
    if (const std::uint32_t n = tally.allowed[i].load())
      list += (list.empty() ? "" : ", ") + std::string(kAllowedMessages[i].id) + " x" + std::to_string(n);
  if (!list.empty())
    std::fprintf(out, "validation: allowed by the best-practices allow-list: %s\n", list.c_str());
}

void print_devices(const std::vector<DeviceInfo>& devices, std::FILE* out) {
  for (const DeviceInfo& d : devices) {
    std::fprintf(out, "%c %d: %s (%s, Vulkan %s, %s) - %s\n", d.chosen ? '*' : ' ', d.index, d.name.c_str(),
                 d.type.c_str(), d.api_version.c_str(), d.driver.c_str(),
                 d.chosen     ? "chosen"
                 : d.suitable ? "suitable, not chosen (a better one exists, or another was asked for)"
                              : ("unsuitable: " + d.reason).c_str());
  }
}

}  // namespace qs::gpu
