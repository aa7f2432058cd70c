// `quatskull check FILE`: validates a keyframes file and reports every problem, compiler style.
#include <cstdio>
#include <memory>
#include <string>

#include "app/cli/commands.h"
#include "app/core/exit_codes.h"
#include "io/keyframes_json.h"

namespace qs::app {

namespace {

std::string plural(std::size_t n, const char* word) {
  return std::to_string(n) + " " + word + (n == 1 ? "" : "s");
}

}  // namespace

Command add_check_command(CLI::App& app) {
  auto file = std::make_shared<std::string>();
  Command c;
  c.sub = app.add_subcommand("check",
                             "Validate a keyframes JSON file (docs/keyframes-format.md). Prints a one-line\n"
                             "summary on stdout and warnings on stderr, or every error on stderr.\n"
                             "Exit codes: 0 valid, 1 invalid or unreadable, 2 usage error.");
  c.sub->add_option("FILE", *file, "Keyframes JSON file")->required();
  c.run = [file] {
    const io::LoadResult r = io::load_keyframes(*file);
    std::size_t errors = 0, warnings = 0;
    for (const io::Diagnostic& d : r.diagnostics) {
      std::fprintf(stderr, "%s\n", d.to_string().c_str());
      ++(d.warning ? warnings : errors);
    }
    if (!r.clip) {
      std::fprintf(stderr, "%s: %s\n", file->c_str(), plural(errors, "error").c_str());
      return static_cast<int>(kExitBadInput);
    }
    std::printf("%s: ok: %s, %.2f\u2013%.2f s, %s%s\n", file->c_str(),
                plural(r.clip->size(), "keyframe").c_str(), static_cast<double>(r.clip->start_time()),
                static_cast<double>(r.clip->end_time()), r.clip->loop() ? "loop" : "no loop",
                warnings ? (", " + plural(warnings, "warning")).c_str() : "");
    return static_cast<int>(kExitOk);
  };
  return c;
}

}  // namespace qs::app
