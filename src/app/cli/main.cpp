// quatskull: one executable, four entry points (window, render, pose, check). See README.md.
#include <cstdio>
#include <exception>

#include <CLI/CLI.hpp>

#include "app/cli/commands.h"
#include "app/core/exit_codes.h"

namespace {

int run(int argc, char** argv) {
  using namespace qs::app;
  CLI::App app{
      "quatskull - Luna's quaternion skull demo (ch. 22) on Vulkan, with or without a GPU.\n"
      "Without a sub-command it opens the desktop demo window.\n"
      "Exit codes: 0 ok, 1 bad input or failed check, 2 usage error, 3 no usable Vulkan device,\n"
      "4 no display."};
  app.set_version_flag("--version", std::string("quatskull ") + QS_VERSION);
  app.require_subcommand(0, 1);
  const Command commands[] = {add_render_command(app), add_pose_command(app), add_check_command(app),
                              add_bench_command(app)};
  auto run_window = add_window_options(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e) == 0 ? kExitOk : kExitUsage;
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e) == 0 ? kExitOk : kExitUsage;
  } catch (const CLI::CallForVersion& e) {
    app.exit(e);
    return kExitOk;
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kExitUsage;
  }
  try {
    for (const Command& c : commands) {
      if (c.sub && c.sub->parsed()) return c.run();
    }
    return run_window();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "quatskull: %s\n", e.what());
    return kExitBadInput;
  }
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (...) {  // never let an exception escape main (std::terminate would print nothing useful)
    std::fputs("quatskull: internal error\n", stderr);
    return qs::app::kExitBadInput;
  }
}
