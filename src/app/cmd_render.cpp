// TEMPORARY placeholder until the render command lands.
#include <cstdio>

#include "app/commands.h"
#include "app/exit_codes.h"

namespace qs::app {
Command add_render_command(CLI::App& app) {
  Command c;
  c.sub = app.add_subcommand("render", "(not yet implemented)");
  c.run = [] {
    std::fprintf(stderr, "quatskull render: not implemented yet\n");
    return kExitUsage;
  };
  return c;
}
}  // namespace qs::app
