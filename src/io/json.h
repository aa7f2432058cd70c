// A small strict RFC 8259 JSON reader that remembers where every value and key starts (line:column),
// because the keyframes validator must point at the offending value and nlohmann::json cannot.
// Recursion is bounded by a nesting limit, so hostile input gives an error, never a stack overflow.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace qs::io::json {

// 1-based. Columns count Unicode code points (a tab is one column), like most editors show them.
struct Position {
  int line = 1;
  int column = 1;
};

enum class Type { Null, Boolean, Number, String, Array, Object };

struct Member;

struct Value {
  Type type = Type::Null;
  Position pos;
  bool boolean = false;
  // Number: the nearest double. out_of_range is set when the literal overflows double (e.g. 1e999);
  // the validator decides whether that is an error. `text` keeps the literal as written.
  double number = 0.0;
  bool out_of_range = false;
  std::string text;             // String: decoded UTF-8; Number: the literal
  std::vector<Value> items;     // Array
  std::vector<Member> members;  // Object, in file order; duplicates are kept (the validator reports them)

  bool is(Type t) const { return type == t; }
  // First member named `key`, or nullptr.
  const Member* find(std::string_view key) const;
};

struct Member {
  std::string key;
  Position key_pos;
  Value value;
};

struct SyntaxError {
  Position pos;
  std::string message;
};

struct ParseResult {
  std::optional<Value> value;        // set on success
  std::optional<SyntaxError> error;  // set on failure
};

inline constexpr int kDefaultMaxDepth = 64;

// Parses one JSON text (a leading UTF-8 byte-order mark is skipped). Arrays/objects nested deeper than
// max_depth are an error. Strings must be valid UTF-8.
ParseResult parse(std::string_view text, int max_depth = kDefaultMaxDepth);

// Human name of a type for messages: "a number", "an object", ...
const char* type_name(Type t);

}  // namespace qs::io::json
