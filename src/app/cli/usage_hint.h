// CLI11's "The following arguments were not expected" in better words: the first word it did not take,
// with the nearest sub-command or option (io::closest_match, as `check` does for keyframe fields).
#pragma once

#include <string>

#include <CLI/CLI.hpp>

namespace qs::app {

// After CLI::ExtrasError: what to print for the arguments that `command` (the sub-command that was
// parsed, or the root app for the window) did not take, e.g. "quatskull: unknown command 'rendr' (did
// you mean 'render'?)" or "quatskull render: unknown option '--tme' (did you mean '--time'?)", each
// followed by "Run with --help for more information."; "" when CLI11 left no argument over, or with
// `options_only` when the first one left over is not an option (after a RequiredError, which a misspelt
// required option causes, but a stray value does not explain). argv is read only for the words' order.
std::string unexpected_arguments_message(const CLI::App& root, const CLI::App& command, int argc,
                                         const char* const* argv, bool options_only);

}  // namespace qs::app
