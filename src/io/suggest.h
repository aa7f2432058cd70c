// "Did you mean ...?" for misspelt field and enum names.
#pragma once

#include <cstddef>
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

namespace qs::io {

// Optimal-string-alignment edit distance (insert, delete, substitute, swap two neighbours), ASCII
// case-insensitive, so "Time" → "time" is 0 and "tranlsation" → "translation" is 1.
std::size_t edit_distance(std::string_view a, std::string_view b);

// The closest candidate if it is near enough to be a plausible typo (distance ≤ 2 and less than half
// the word), otherwise "".
std::string closest_match(std::string_view word, std::initializer_list<std::string_view> candidates);
// The same over names known only at run time (the command line's sub-commands and options).
std::string closest_match(std::string_view word, const std::vector<std::string>& candidates);

}  // namespace qs::io
