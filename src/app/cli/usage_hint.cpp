// CLI11's leftover arguments as the first unknown word with the nearest known one (see usage_hint.h).
#include "app/cli/usage_hint.h"

#include <algorithm>
#include <vector>

#include "io/suggest.h"

namespace qs::app {

namespace {

// The arguments CLI11 left over, in command-line order (CLI11 keeps them in another order).
std::vector<std::string> left_over(const CLI::App& root, int argc, const char* const* argv) {
  std::vector<std::string> rest = root.remaining(true), ordered;
  for (int i = 1; i < argc; ++i) {
    const auto it = std::find(rest.begin(), rest.end(), argv[i]);
    if (it == rest.end()) continue;
    ordered.push_back(*it);
    rest.erase(it);
  }
  ordered.insert(ordered.end(), rest.begin(), rest.end());
  return ordered;
}

// The option of `command` nearest to `word` ("--tme" -> "--time"), or "". Names are compared without
// their dashes, so that the dashes do not count towards "near"; hidden test hooks (no group) are left out.
std::string nearest_option(const CLI::App& command, const std::string& word) {
  std::vector<std::string> names;
  for (const CLI::Option* o : command.get_options()) {
    if (o->get_group().empty()) continue;
    names.insert(names.end(), o->get_lnames().begin(), o->get_lnames().end());
    names.insert(names.end(), o->get_snames().begin(), o->get_snames().end());
  }
  const std::size_t dashes = word.find_first_not_of('-');
  if (dashes == std::string::npos) return "";
  const std::string guess = io::closest_match(word.substr(dashes), names);
  return guess.empty() ? "" : (guess.size() == 1 ? "-" : "--") + guess;
}

std::vector<std::string> command_names(const CLI::App& root) {
  std::vector<std::string> names;
  for (const CLI::App* sub : root.get_subcommands([](const CLI::App*) { return true; }))
    names.push_back(sub->get_name());
  return names;
}

std::string joined(const std::vector<std::string>& words, const char* separator) {
  std::string s;
  for (const std::string& w : words) s += (s.empty() ? "" : separator) + w;
  return s;
}

std::string did_you_mean(const std::string& guess) {
  return guess.empty() ? "" : " (did you mean '" + guess + "'?)";
}

}  // namespace

std::string unexpected_arguments_message(const CLI::App& root, const CLI::App& command, int argc,
                                         const char* const* argv, bool options_only) {
  const std::vector<std::string> extras = left_over(root, argc, argv);
  const bool window = &command == &root;
  const std::string who = window ? "quatskull: " : "quatskull " + command.get_name() + ": ";
  const std::string more = "\nRun with --help for more information.\n";
  if (extras.empty()) return "";
  const std::string& first = extras.front();
  if (first.size() > 1 && first[0] == '-') {
    const std::string name = first.substr(0, first.find('='));
    return who + "unknown option '" + name + "'" + did_you_mean(nearest_option(command, name)) + more;
  }
  if (options_only) return "";
  if (window) {
    const std::vector<std::string> commands = command_names(root);
    const std::string guess = io::closest_match(first, commands);
    return who + "unknown command '" + first + "'" +
           (guess.empty() ? "; the commands are " + joined(commands, ", ") + " (or none, for the window)"
                          : did_you_mean(guess)) +
           more;
  }
  return who + "the following arguments were not expected: " + joined(extras, " ") + more;
}

}  // namespace qs::app
