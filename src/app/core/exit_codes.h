// Exit codes shared by every sub-command (documented in the README and in --help).
#pragma once

namespace qs::app {
enum ExitCode : int {
  kExitOk = 0,
  kExitBadInput = 1,   // bad input file or a failed check
  kExitUsage = 2,      // command-line usage error
  kExitNoVulkan = 3,   // no Vulkan driver / no suitable device
  kExitNoDisplay = 4,  // the window was asked for but there is no display
};
}  // namespace qs::app
