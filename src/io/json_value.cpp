// The parsed document's read side: Value and Document accessors, type names, and the two text helpers
// the parser shares with them (line:column bookkeeping and string decoding). The parser is json.cpp.
#include "io/json.h"

#include <charconv>

namespace qs::io::json {

namespace {

void append_utf8(std::string& out, std::uint32_t cp) {
  if (cp < 0x80) {
    out += static_cast<char>(cp);
  } else if (cp < 0x800) {
    out += static_cast<char>(0xC0 | (cp >> 6));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else if (cp < 0x10000) {
    out += static_cast<char>(0xE0 | (cp >> 12));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (cp >> 18));
    out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  }
}

std::uint32_t hex_value(std::string_view s) {
  std::uint32_t v = 0;
  for (char c : s) v = v * 16 + std::uint32_t(c <= '9' ? c - '0' : (c | 0x20) - 'a' + 10);
  return v;
}

}  // namespace

namespace detail {

// The line:column bookkeeping of one byte (columns count code points: continuation bytes don't).
void advance(Position& p, unsigned char c) {
  if (c == '\n') {
    ++p.line;
    p.column = 1;
  } else if ((c & 0xC0) != 0x80 && c != '\r') {
    ++p.column;
  }
}

// Decodes the body of a string the parser has already checked (escapes well formed, UTF-8 valid).
std::string decode(std::string_view raw) {
  std::string out;
  out.reserve(raw.size());
  for (std::size_t i = 0; i < raw.size(); ++i) {
    if (raw[i] != '\\') {
      out += raw[i];
      continue;
    }
    const char c = raw[++i];
    switch (c) {
      case 'b':
        out += '\b';
        break;
      case 'f':
        out += '\f';
        break;
      case 'n':
        out += '\n';
        break;
      case 'r':
        out += '\r';
        break;
      case 't':
        out += '\t';
        break;
      case 'u': {
        std::uint32_t cp = hex_value(raw.substr(i + 1, 4));
        i += 4;
        if (cp >= 0xD800 && cp <= 0xDBFF) {  // the parser made sure a low surrogate follows
          cp = 0x10000 + ((cp - 0xD800) << 10) + (hex_value(raw.substr(i + 3, 4)) - 0xDC00);
          i += 6;
        }
        append_utf8(out, cp);
        break;
      }
      default:  // " \ /
        out += c;
    }
  }
  return out;
}

}  // namespace detail

const char* type_name(Type t) {
  switch (t) {
    case Type::Null:
      return "null";
    case Type::Boolean:
      return "a boolean";
    case Type::Number:
      return "a number";
    case Type::String:
      return "a string";
    case Type::Array:
      return "an array";
    case Type::Object:
      return "an object";
  }
  return "?";
}

// ---- Value ----

const detail::Node& Value::node() const {
  return doc_->nodes_[index_];
}

std::uint32_t Value::next() const {
  const detail::Node& n = node();
  return n.type == Type::Array || n.type == Type::Object ? n.extent : index_ + 1;
}

Position Value::pos() const {
  return doc_->position(node().offset);
}

double Value::number() const {
  const detail::Node& n = node();
  double v = 0.0;
  if (n.type != Type::Number || (n.flags & detail::kOutOfRange)) return v;
  const char* first = doc_->text_.data() + n.offset;
  std::from_chars(first, first + n.extent, v);
  return v;
}

std::string Value::text() const {
  const detail::Node& n = node();
  if (n.type == Type::Number) return std::string(doc_->text_.substr(n.offset, n.extent));
  if (n.type != Type::String) return {};
  const std::string_view raw = doc_->text_.substr(n.offset + 1, n.extent);
  return (n.flags & detail::kEscaped) ? detail::decode(raw) : std::string(raw);
}

bool Value::text_equals(std::string_view s) const {
  const detail::Node& n = node();
  if (n.type != Type::String) return false;
  if (n.flags & detail::kEscaped) return text() == s;
  return doc_->text_.substr(n.offset + 1, n.extent) == s;
}

Value::Items Value::items() const {
  if (type() != Type::Array) return {doc_, 0, 0};
  return {doc_, index_ + 1, node().extent};
}

Value::Members Value::members() const {
  if (type() != Type::Object) return {doc_, 0, 0};
  return {doc_, index_ + 1, node().extent};
}

std::size_t Value::size() const {
  std::size_t n = 0;
  if (is(Type::Array))
    for (auto it = items().begin(); it != items().end(); ++it) ++n;
  if (is(Type::Object))
    for (auto it = members().begin(); it != members().end(); ++it) ++n;
  return n;
}

Value Value::item(std::size_t i) const {
  auto it = items().begin();
  for (; i > 0; --i) ++it;
  return *it;
}

std::optional<Member> Value::find(std::string_view key) const {
  for (const Member m : members())
    if (m.key.text_equals(key)) return m;
  return std::nullopt;
}

// ---- Document ----

Position Document::position(std::uint32_t offset) const {
  // The last checkpoint at or before offset (there is always one at the start of the text).
  std::size_t lo = 0, hi = checkpoints_.size();
  while (hi - lo > 1) {
    const std::size_t mid = (lo + hi) / 2;
    (checkpoints_[mid].offset <= offset ? lo : hi) = mid;
  }
  const Checkpoint& c = checkpoints_[lo];
  Position p = c.pos;
  for (std::uint32_t i = c.offset; i < offset && i < text_.size(); ++i)
    detail::advance(p, static_cast<unsigned char>(text_[i]));
  return p;
}

// ---- Parser ----
}  // namespace qs::io::json
