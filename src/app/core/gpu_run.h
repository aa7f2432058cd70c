// The one way the front ends (`render`, `bench` and the window) get a Vulkan device.
#pragma once

#include <functional>
#include <vector>

#include "app/core/cli_options.h"
#include "gpu/context.h"

namespace qs::app {

// What a front end needs from the device beyond rendering: the window's surface and swapchain extensions.
struct GpuRequest {
  std::vector<const char*> instance_extensions;
  std::vector<const char*> device_extensions;
};

// --list-devices: prints every device and returns 0 (body is not called and may be empty). Otherwise
// opens the device the options ask for and returns body(ctx); with --validate, once the context is gone
// (so destroy-time reports such as leaks count too) it prints "validation: N messages" and turns a 0
// result into 1 when N > 0; when body throws, it prints the count before the exception goes on.
// Throws gpu::NoDeviceError (exit 3, see cli/main.cpp) when Vulkan or a suitable device is missing.
int run_with_gpu(const GpuCliOptions& o, const std::function<int(gpu::Context&)>& body,
                 const GpuRequest& request = {});

}  // namespace qs::app
