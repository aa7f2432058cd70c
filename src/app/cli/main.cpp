// quatskull: one executable, six entry points (window, render, pose, check, bench, export). See README.md.
// This file is the one place where errors become exit codes, and where the facts the lower layers
// report get the hint that names the option to try.
#include <malloc.h>

#include <cstdio>
#include <exception>
#include <string>

#include <CLI/CLI.hpp>

#include "app/cli/commands.h"
#include "app/cli/usage_hint.h"
#include "app/core/exit_codes.h"
#include "app/window/glfw_window.h"
#include "app/window/window_app.h"
#include "gpu/context.h"

namespace {

using namespace qs::app;

int fail(const std::string& message, int code) {
  std::fprintf(stderr, "quatskull: %s\n", message.c_str());
  return code;
}

bool given(const CLI::App& command, const char* option) {
  const CLI::Option* o = command.get_option_no_throw(option);
  return o && o->count() > 0;
}

// The first root (window) option given on the command line, or "" when none was.
std::string window_option_given(const CLI::App& app) {
  for (const CLI::Option* o : app.get_options())
    if (o->count() > 0 && !o->get_lnames().empty()) return "--" + o->get_lnames().front();
  return "";
}

// `command` is what ran (a sub-command, or the root app for the window).
int exit_code_for(const std::exception_ptr& error, const CLI::App& command) {
  try {
    std::rethrow_exception(error);
  } catch (const NoDisplayError& e) {
    return fail(e.what(), kExitNoDisplay);
  } catch (const qs::gpu::NoSuchDeviceError& e) {
    return fail(e.what() + std::string(" (--list-devices lists them)"), kExitUsage);
  } catch (const qs::gpu::NoDeviceError& e) {
    const char* hint = given(command, "--device")
                           ? " (--list-devices shows how the devices are numbered and why "
                             "each is or is not used)"
                           : "";
    return fail(e.what() + std::string(hint), kExitNoVulkan);
  } catch (const NoPresentError& e) {
    return fail(e.what() + std::string(" (pick another with --device N; --list-devices lists them)"),
                kExitBadInput);
  } catch (const std::exception& e) {
    return fail(e.what(), kExitBadInput);
  } catch (...) {  // never let an exception escape main (std::terminate would print nothing useful)
    return fail("internal error", kExitBadInput);
  }
}

int run(int argc, char** argv) {
  CLI::App app{
      "quatskull - Luna's quaternion skull demo (ch. 22) on Vulkan, with or without a GPU.\n"
      "Without a sub-command it opens the demo window.\n"
      "Exit codes: 0 ok, 1 bad input or failed check, 2 usage error, 3 no usable Vulkan device,\n"
      "4 no display.",
      "quatskull"};  // a name, so that `Usage:` does not print the full argv[0]
  app.set_version_flag("--version", std::string("quatskull ") + QS_VERSION);
  app.require_subcommand(0, 1);
  const Command commands[] = {add_render_command(app), add_pose_command(app), add_check_command(app),
                              add_bench_command(app), add_export_command(app)};
  const Command window{&app, add_window_options(app)};
  const auto chosen_command = [&] {
    const Command* chosen = &window;
    for (const Command& c : commands)
      if (c.sub->parsed()) chosen = &c;
    return chosen;
  };
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {  // --help and --version too: CLI11 prints them, exit code 0
    // A word CLI11 did not take is named first: a misspelt `--tme` is also why `--time` is "required".
    const bool required = dynamic_cast<const CLI::RequiredError*>(&e) != nullptr;
    if (required || dynamic_cast<const CLI::ExtrasError*>(&e))
      if (const std::string m =
              unexpected_arguments_message(app, *chosen_command()->sub, argc, argv, required);
          !m.empty()) {
        std::fputs(m.c_str(), stderr);
        return kExitUsage;
      }
    return app.exit(e) == 0 ? kExitOk : kExitUsage;
  }
  const Command* chosen = chosen_command();
  if (chosen != &window) {
    if (const std::string misplaced = window_option_given(app); !misplaced.empty()) {
      std::fprintf(stderr,
                   "quatskull: %s was given before '%s': options before a sub-command belong to the window "
                   "and would be ignored; put it after the sub-command, e.g. quatskull %s %s ...\n"
                   "Run with --help for more information.\n",
                   misplaced.c_str(), chosen->sub->get_name().c_str(), chosen->sub->get_name().c_str(),
                   misplaced.c_str());
      return kExitUsage;
    }
  }
  try {
    return chosen->run();
  } catch (...) {
    return exit_code_for(std::current_exception(), *chosen->sub);
  }
}

// lavapipe's queue thread mallocs and frees a block of megabytes for the skull's draw every frame. Under
// glibc's sliding thresholds that block is often just above the trim threshold, so each free hands its
// pages back to the kernel (madvise) and the next frame faults every one of them in again: 3-4x the CPU
// of a cached frame (`quatskull bench`, process cpu). The thresholds fixed at the most glibc slides them
// to (32 MB mmap, twice that trim) keep such blocks in the heap for the next frame.
void keep_freed_memory_for_reuse() {
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 64 << 20);
}

}  // namespace

int main(int argc, char** argv) {
  keep_freed_memory_for_reuse();
  try {
    return run(argc, argv);
  } catch (...) {  // e.g. bad_alloc while setting up the command line
    std::fputs("quatskull: internal error\n", stderr);
    return kExitBadInput;
  }
}
