// A small strict RFC 8259 JSON reader that keeps where every value and key starts (its byte offset,
// turned into line:column when asked), which nlohmann::json cannot: the keyframes validator points at
// the offending value, and the editor (keyframes_authored.h) rewrites only the values that changed.
// Recursion is bounded by a nesting limit, so hostile input gives an error, never a stack overflow.
//
// Memory is bounded per input byte, for any input: the tree is 12 bytes per value in one flat,
// chunked table (no per-value allocation), strings and numbers are read from the input text when asked
// for, and positions are computed from a sparse table of checkpoints. Every value but the first needs
// a separator byte before it ('[', ',' or ':'), so a text of n bytes has at most (n + 1) / 2 values:
// the tree never takes more than 6 bytes per input byte.
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <iterator>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "base/json_depth.h"

namespace qs::io::json {

// 1-based. Columns count Unicode code points (a tab is one column), like most editors show them.
struct Position {
  int line = 1;
  int column = 1;
  bool operator==(const Position&) const = default;
};

enum class Type : std::uint8_t { Null, Boolean, Number, String, Array, Object };

class Document;
struct ParseResult;
struct Member;

namespace detail {
struct Node {
  std::uint32_t offset;  // where the value starts in the text
  std::uint32_t extent;  // Array/Object: index one past the last descendant; String/Number: bytes of text
  Type type;
  std::uint8_t flags;  // kTrue, kOutOfRange, kEscaped
};
inline constexpr std::uint8_t kTrue = 1, kOutOfRange = 2, kEscaped = 4;
// The line:column bookkeeping of one byte (columns count code points: continuation bytes don't).
void advance(Position& p, unsigned char c);
// Decodes the body of a string the parser has already checked (escapes well formed, UTF-8 valid).
std::string decode(std::string_view raw);
}  // namespace detail

// A handle on one value of a Document: two words, copied freely, valid while the Document lives.
class Value {
 public:
  Type type() const { return node().type; }
  bool is(Type t) const { return type() == t; }
  Position pos() const;
  bool boolean() const { return (node().flags & detail::kTrue) != 0; }
  // Number: the nearest double, or 0 when out_of_range (the literal overflows double, e.g. 1e999, or
  // underflows to zero); the validator decides whether that is an error.
  double number() const;
  bool out_of_range() const { return (node().flags & detail::kOutOfRange) != 0; }
  // String: the decoded UTF-8. Number: the literal as written. Other types: empty.
  std::string text() const;
  // String only: compares the decoded text with s without building a string when it has no escapes.
  bool text_equals(std::string_view s) const;

  template <typename T>
  class Children;
  using Items = Children<Value>;
  using Members = Children<Member>;
  Items items() const;              // Array: the elements in order (empty range for other types)
  Members members() const;          // Object: the members in file order; duplicates are kept
  std::size_t size() const;         // number of items or members (counted by walking: O(size))
  Value item(std::size_t i) const;  // Array: element i < size() (walks: O(i))
  // Object: the first member named `key`.
  std::optional<Member> find(std::string_view key) const;

 private:
  friend class Document;
  friend class Parser;
  Value(const Document* doc, std::uint32_t index) : doc_(doc), index_(index) {}
  const detail::Node& node() const;
  std::uint32_t next() const;  // index of the value after this one and its descendants
  const Document* doc_;
  std::uint32_t index_;
};

struct Member {
  Value key;  // a String; key.text() is the name, key.pos() where it is written
  Value value;
};

// The children of an array (T = Value) or of an object (T = Member: a key node followed by its value
// node), in document order: a forward range over the flat node table.
template <typename T>
class Value::Children {
  static constexpr std::uint32_t kValueOffset = std::is_same_v<T, Member> ? 1 : 0;

 public:
  class iterator {
   public:
    using iterator_category = std::forward_iterator_tag;
    using value_type = T;
    using difference_type = std::ptrdiff_t;
    using pointer = void;
    using reference = T;
    iterator() = default;
    T operator*() const {
      if constexpr (kValueOffset == 1) {
        return {Value(doc_, i_), Value(doc_, i_ + 1)};
      } else {
        return Value(doc_, i_);
      }
    }
    iterator& operator++() {
      i_ = Value(doc_, i_ + kValueOffset).next();
      return *this;
    }
    iterator operator++(int) {
      iterator old = *this;
      ++*this;
      return old;
    }
    bool operator==(const iterator& o) const { return i_ == o.i_; }

   private:
    friend class Children;
    iterator(const Document* doc, std::uint32_t i) : doc_(doc), i_(i) {}
    const Document* doc_ = nullptr;
    std::uint32_t i_ = 0;
  };
  iterator begin() const { return {doc_, first_}; }
  iterator end() const { return {doc_, end_}; }
  bool empty() const { return first_ == end_; }

 private:
  friend class Value;
  Children(const Document* doc, std::uint32_t first, std::uint32_t end)
      : doc_(doc), first_(first), end_(end) {}
  const Document* doc_;
  std::uint32_t first_, end_;
};

// A parsed JSON text. It reads strings and numbers from the text it was parsed from, so that text must
// outlive it (and every Value taken from it). Movable, not copyable; moving it invalidates Values.
class Document {
 public:
  Document(const Document&) = delete;
  Document& operator=(const Document&) = delete;
  Document(Document&&) = default;
  Document& operator=(Document&&) = default;

  Value root() const { return Value(this, 0); }
  // line:column of a byte offset into the text (a checkpoint lookup plus a short scan).
  Position position(std::uint32_t offset) const;
  std::size_t value_count() const { return nodes_.size(); }

 private:
  friend class Value;
  friend class Parser;
  struct Checkpoint {
    std::uint32_t offset;
    Position pos;
  };
  friend ParseResult parse(std::string_view text, int max_depth);
  explicit Document(std::string_view text) : text_(text) {}
  std::string_view text_;
  std::deque<detail::Node> nodes_;       // pre-order; a deque grows without copying or doubling
  std::vector<Checkpoint> checkpoints_;  // every kCheckpointBytes of text
};

struct SyntaxError {
  Position pos;
  std::string message;
};

struct ParseResult {
  std::optional<Document> document;  // set on success
  std::optional<SyntaxError> error;  // set on failure
};

// Parses one JSON text (a leading UTF-8 byte-order mark is skipped). Arrays/objects nested deeper than
// max_depth are an error, as is a text of 4 GiB or more. Strings must be valid UTF-8. The Document
// refers to `text`: keep it alive.
ParseResult parse(std::string_view text, int max_depth = base::kMaxJsonDepth);

// The type the top-level value has by its first character, without parsing the rest, and where that
// character is; nullopt when no value can start there. Lets a caller refuse by shape at once.
std::optional<Type> leading_type(std::string_view text, Position& pos);

// Human name of a type for messages: "a number", "an object", ...
const char* type_name(Type t);

}  // namespace qs::io::json
