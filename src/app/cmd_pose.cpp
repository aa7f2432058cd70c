// TEMPORARY placeholder until the pose command lands.
#include <cstdio>

#include "app/commands.h"
#include "app/exit_codes.h"

namespace qs::app {
Command add_pose_command(CLI::App& app) {
  Command c;
  c.sub = app.add_subcommand("pose", "(not yet implemented)");
  c.run = [] {
    std::fprintf(stderr, "quatskull pose: not implemented yet\n");
    return kExitUsage;
  };
  return c;
}
}  // namespace qs::app
