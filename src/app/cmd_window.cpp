// TEMPORARY placeholder until the desktop demo lands.
#include <cstdio>

#include "app/commands.h"
#include "app/exit_codes.h"

namespace qs::app {
std::function<int()> add_window_options(CLI::App&) {
  return [] {
    std::fprintf(stderr, "quatskull: the window is not implemented yet; use `quatskull render`\n");
    return kExitNoDisplay;
  };
}
}  // namespace qs::app
