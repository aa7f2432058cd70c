// `quatskull check FILE...`: validates keyframes files and reports every problem, compiler style.
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "app/cli/commands.h"
#include "app/core/exit_codes.h"
#include "io/keyframes_json.h"

namespace qs::app {

namespace {

std::string plural(std::size_t n, const char* word) {
  return std::to_string(n) + " " + word + (n == 1 ? "" : "s");
}

// Checks one file ("-": standard input, labelled <stdin>); true when it is valid.
bool check_one(const std::string& file) {
  io::LoadResult r;
  std::string label = file;
  if (file == "-") {
    label = "<stdin>";
    std::string text;
    char buf[65536];
    std::size_t n = 0;
    while ((n = std::fread(buf, 1, sizeof buf, stdin)) > 0 && text.size() <= io::kMaxKeyframesFileBytes)
      text.append(buf, n);
    if (text.size() > io::kMaxKeyframesFileBytes) {
      std::fprintf(stderr, "%s: larger than %ju bytes\n", label.c_str(), io::kMaxKeyframesFileBytes);
      return false;
    }
    r = io::parse_keyframes(text, label);
  } else {
    r = io::load_keyframes(file);
  }
  std::size_t errors = 0, warnings = 0;
  for (const io::Diagnostic& d : r.diagnostics) {
    std::fprintf(stderr, "%s\n", d.to_string().c_str());
    ++(d.warning ? warnings : errors);
  }
  if (!r.clip) {
    std::fprintf(stderr, "%s: %s\n", label.c_str(), plural(errors, "error").c_str());
    return false;
  }
  std::printf("%s: ok: %s, %.2f\u2013%.2f s, %s%s\n", label.c_str(),
              plural(r.clip->size(), "keyframe").c_str(), static_cast<double>(r.clip->start_time()),
              static_cast<double>(r.clip->end_time()), r.clip->loop() ? "loop" : "no loop",
              warnings ? (", " + plural(warnings, "warning")).c_str() : "");
  return true;
}

}  // namespace

Command add_check_command(CLI::App& app) {
  auto files = std::make_shared<std::vector<std::string>>();
  Command c;
  c.sub = app.add_subcommand("check",
                             "Validate keyframes JSON files (docs/keyframes-format.md); '-' reads standard\n"
                             "input. Prints a one-line summary per valid file on stdout and warnings on\n"
                             "stderr, or every error on stderr.\n"
                             "Exit codes: 0 all valid, 1 any invalid or unreadable, 2 usage error.");
  c.sub->add_option("FILE", *files, "Keyframes JSON files ('-' for standard input)")->required();
  c.run = [files] {
    bool all_ok = true;
    for (const std::string& f : *files) all_ok = check_one(f) && all_ok;
    std::fflush(stdout);
    return static_cast<int>(all_ok ? kExitOk : kExitBadInput);
  };
  return c;
}

}  // namespace qs::app
