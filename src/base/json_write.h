// Writing JSON text, the one writer of every JSON output (`pose`, keyframes files and the editor's
// edits, the window's --report, `bench --json`, skullgen's glTF): strings escaped, numbers with %.9g
// in every locale (base/format_number.h), objects and arrays built from values already written. Each
// function returns one value's text, so a file with its own layout (a keyframes file's line breaks)
// puts the pieces together itself. Nothing here parses JSON.
#pragma once

#include <cstdint>
#include <initializer_list>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace qs::base::json {

using Field = std::pair<const char*, std::string>;  // key, value as JSON text

// Spaced: ", " between items and ": " after a key, on one line (what people and `pose` read).
// Compact: no spaces at all (a GLB's JSON chunk).
enum class Layout { Spaced, Compact };

std::string str(std::string_view s);
std::string num(double v);  // %.9g: a float reads back exactly; "inf"/"nan" are the caller's to avoid
std::string num(std::uint64_t v);
const char* boolean(bool b);
// {"key": value, ...} on one line.
std::string object(std::initializer_list<Field> fields, Layout layout = Layout::Spaced);
std::string object(const std::vector<Field>& fields, Layout layout = Layout::Spaced);
// The same, one field per line, two-space indented, a newline at the end (a file's top level).
std::string document(const std::vector<Field>& fields);

// [each(item), ...] over any range.
template <class Range, class F>
std::string array(const Range& items, F&& each, Layout layout = Layout::Spaced) {
  const char* sep = layout == Layout::Spaced ? ", " : ",";
  std::string out = "[";
  for (const auto& item : items) {
    if (out.size() > 1) out += sep;
    out += each(item);
  }
  return out + "]";
}

// [a, b, c] with num(): a vector's or matrix's components.
std::string numbers(std::initializer_list<float> values, Layout layout = Layout::Spaced);

}  // namespace qs::base::json
