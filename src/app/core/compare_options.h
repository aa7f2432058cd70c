// --compare LIST, the interpolation lab's option on `render` and the window: which methods the compare
// grid shows (anim::Method, one cell each, in the order given); and --compare-skin, the grid of a skinned
// --model's two skinnings (issue 22).
#pragma once

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include <CLI/CLI.hpp>

#include "anim/compare.h"
#include "render/scene.h"

namespace qs::app {

// "slerp, nlerp, lerp, euler, matrix, squad": every method's name, for messages and --help.
std::string method_names();

// "slerp,nlerp,euler" -> those methods in that order (spaces around names are allowed). Throws
// std::invalid_argument with a sentence for an empty list, an empty name ("slerp,,euler"), an unknown
// name (listing the six) or a name given twice.
std::vector<anim::Method> parse_method_list(std::string_view text);

// parse_method_list as an option check: a bad list is a usage error (exit 2) with that sentence.
CLI::Validator method_list_check();

// --compare-skin's cells, in order: the same pose skinned by linear blend, then by dual quaternions.
inline constexpr std::array<render::SkinMode, 2> kCompareSkinModes{render::SkinMode::kLbs,
                                                                   render::SkinMode::kDqs};
// Before any loading: why --compare-skin (`compare_skin`) cannot go with --compare `compare` (both make
// the grid's cells) or without a model (`model`: app::scene_model, --model or a bundled clip's; the skull
// has no skin), a usage error (exit 2); "" when it can.
std::string compare_skin_usage_problem(bool compare_skin, const std::string& compare,
                                       const std::string& model);
// The capture's compare_skin cells: kCompareSkinModes with --compare-skin, else none.
std::vector<render::SkinMode> compare_skin_cells(bool compare_skin);
// After loading --model `model`: throws std::runtime_error (exit 1, bad input) naming it when
// --compare-skin was given and the model has no skin (`skinned` false).
void require_skin_to_compare(bool compare_skin, const std::string& model, bool skinned);

}  // namespace qs::app
