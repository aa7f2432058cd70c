// TEMPORARY placeholder until the check command lands.
#include <cstdio>

#include "app/commands.h"
#include "app/exit_codes.h"

namespace qs::app {
Command add_check_command(CLI::App& app) {
  Command c;
  c.sub = app.add_subcommand("check", "(not yet implemented)");
  c.run = [] {
    std::fprintf(stderr, "quatskull check: not implemented yet\n");
    return kExitUsage;
  };
  return c;
}
}  // namespace qs::app
