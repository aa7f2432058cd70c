// Writing JSON text (the window's --report, `bench --json`): strings escaped, numbers that read back
// exactly, objects and arrays built from already-written values. Nothing here parses JSON.
#pragma once

#include <cstdint>
#include <initializer_list>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace qs::app::json {

using Field = std::pair<const char*, std::string>;  // key, value as JSON text

std::string str(std::string_view s);
std::string num(double v);  // %.9g: a float reads back exactly
std::string num(std::uint64_t v);
const char* boolean(bool b);
// {"key": value, ...} on one line.
std::string object(std::initializer_list<Field> fields);
// The same, one field per line, two-space indented, a newline at the end (a file's top level).
std::string document(const std::vector<Field>& fields);

template <class T, class F>
std::string array(const std::vector<T>& items, F&& each) {
  std::string out = "[";
  for (const T& item : items) out += (out.size() > 1 ? ", " : "") + each(item);
  return out + "]";
}

}  // namespace qs::app::json
