// Each sub-command lives in its own cmd_*.cpp and registers itself on the CLI11 app here.
#pragma once

#include <functional>

#include <CLI/CLI.hpp>

namespace qs::app {

// A registered sub-command: `sub` is its CLI11 node; `run` is called when it was the one parsed and
// returns the process exit code (see exit_codes.h).
struct Command {
  CLI::App* sub = nullptr;
  std::function<int()> run;
};

Command add_pose_command(CLI::App& app);
Command add_check_command(CLI::App& app);
Command add_render_command(CLI::App& app);
Command add_bench_command(CLI::App& app);
Command add_export_command(CLI::App& app);
// The window (no sub-command): its options live on the root app.
std::function<int()> add_window_options(CLI::App& app);

}  // namespace qs::app
