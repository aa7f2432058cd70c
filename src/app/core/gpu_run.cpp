#include "app/core/gpu_run.h"

#include <cstdio>
#include <exception>
#include <memory>

#include "app/core/exit_codes.h"

namespace qs::app {

int run_with_gpu(const GpuCliOptions& o, const std::function<int(gpu::Context&)>& body,
                 const GpuRequest& request) {
  if (o.list_devices) {
    gpu::print_devices(gpu::list_devices(o.device), stdout);
    return kExitOk;
  }
  std::shared_ptr<const gpu::ValidationTally> tally;
  int rc = kExitOk;
  std::exception_ptr error;  // a failed run is counted too: its error path is where leaks hide
  {
    gpu::Context ctx({.validate = o.validate,
                      .best_practices = o.best_practices,
                      .device_index = o.device,
                      .instance_extensions = request.instance_extensions,
                      .device_extensions = request.device_extensions});
    tally = ctx.validation_tally();
    try {
      rc = body(ctx);
    } catch (...) {
      error = std::current_exception();
    }
  }
  if (o.validate) {
    gpu::print_allowed(*tally, stderr);
    const std::uint32_t n = tally->failing.load();
    std::fprintf(stderr, "validation: %u messages\n", n);
    if (n > 0 && rc == kExitOk) rc = kExitBadInput;
  }
  if (error) std::rethrow_exception(error);
  return rc;
}

}  // namespace qs::app
