#include "app/core/compare_options.h"

#include <algorithm>
#include <stdexcept>

#include "io/suggest.h"

namespace qs::app {

namespace {
// " (did you mean 'slerp'?)" for a near miss (at most two edits, less than half the word), else "".
std::string suggestion(std::string_view name) {
  std::string guess;
  std::size_t best = 3;
  for (anim::Method m : anim::kAllMethods) {
    const std::string_view candidate = anim::method_name(m);
    const std::size_t d = io::edit_distance(name, candidate);
    if (d < best && 2 * d < std::max(name.size(), candidate.size())) best = d, guess = candidate;
  }
  return guess.empty() ? "" : " (did you mean '" + guess + "'?)";
}

std::string_view trim(std::string_view s) {
  const auto space = [](char c) { return c == ' ' || c == '\t'; };
  while (!s.empty() && space(s.front())) s.remove_prefix(1);
  while (!s.empty() && space(s.back())) s.remove_suffix(1);
  return s;
}
}  // namespace

std::string method_names() {
  std::string out;
  for (anim::Method m : anim::kAllMethods)
    out += (out.empty() ? "" : ", ") + std::string(anim::method_name(m));
  return out;
}

std::vector<anim::Method> parse_method_list(std::string_view text) {
  const std::string expected = "expected a comma-separated list of methods from " + method_names();
  if (trim(text).empty()) throw std::invalid_argument("no method given; " + expected);
  std::vector<anim::Method> out;
  std::size_t begin = 0;
  while (begin <= text.size()) {
    const std::size_t comma = std::min(text.find(',', begin), text.size());
    const std::string_view name = trim(text.substr(begin, comma - begin));
    if (name.empty())
      throw std::invalid_argument("empty method name in '" + std::string(text) + "'; " + expected);
    const std::optional<anim::Method> m = anim::parse_method(name);
    if (!m)
      throw std::invalid_argument("unknown method '" + std::string(name) + "'" + suggestion(name) + "; " +
                                  expected);
    if (std::find(out.begin(), out.end(), *m) != out.end())
      throw std::invalid_argument("method '" + std::string(name) + "' is listed twice in '" +
                                  std::string(text) + "'; each method gets one cell");
    out.push_back(*m);
    begin = comma + 1;
  }
  return out;
}

CLI::Validator method_list_check() {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        try {
          parse_method_list(s);
        } catch (const std::invalid_argument& e) {
          return e.what();
        }
        return "";
      },
      "METHOD,...");
}

std::string compare_skin_usage_problem(bool compare_skin, const std::string& compare,
                                       const std::string& model) {
  if (!compare_skin) return "";
  if (!compare.empty())
    return "--compare-skin and --compare " + compare +
           " both choose the grid's cells (LBS | DQS of one pose, or one cell per interpolation method); "
           "give one of them";
  if (model.empty())
    return "--compare-skin shows a skinned model's LBS and DQS side by side and the skull has no skin; "
           "give a skinned --model (a glTF with a skin or an .m3d), e.g. --model assets/models/twist_rig.glb";
  return "";
}

std::vector<render::SkinMode> compare_skin_cells(bool compare_skin) {
  if (!compare_skin) return {};
  return {kCompareSkinModes.begin(), kCompareSkinModes.end()};
}

void require_skin_to_compare(bool compare_skin, const std::string& model, bool skinned) {
  if (compare_skin && !skinned)
    throw std::runtime_error(
        "--model " + model +
        ": has no skinned mesh (no glTF skin, not an .m3d), so --compare-skin has no "
        "LBS and DQS to show; expected a skinned model, e.g. assets/models/twist_rig.glb");
}

}  // namespace qs::app
