// --compare LIST, the interpolation lab's option on `render` and the window: which methods the compare
// grid shows (anim::Method, one cell each, in the order given).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <CLI/CLI.hpp>

#include "anim/compare.h"

namespace qs::app {

// "slerp, nlerp, lerp, euler, matrix, squad": every method's name, for messages and --help.
std::string method_names();

// "slerp,nlerp,euler" -> those methods in that order (spaces around names are allowed). Throws
// std::invalid_argument with a sentence for an empty list, an empty name ("slerp,,euler"), an unknown
// name (listing the six) or a name given twice.
std::vector<anim::Method> parse_method_list(std::string_view text);

// parse_method_list as an option check: a bad list is a usage error (exit 2) with that sentence.
CLI::Validator method_list_check();

}  // namespace qs::app
