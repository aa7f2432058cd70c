// The JSON parser: one pass over the text into a Document's flat node list, with bounded depth and
// positions for every error. The read side (Value, Document accessors) is json_value.cpp.
#include "io/json.h"

#include <charconv>
#include <cstdio>
#include <utility>

namespace qs::io::json {

namespace {

// Positions are kept every this many bytes of text, so finding one scans at most this far.
constexpr std::uint32_t kCheckpointBytes = 4096;

// Thrown inside the parser only; parse() turns it into a SyntaxError.
struct Failure {
  Position pos;
  std::string message;
};

std::size_t bom_length(std::string_view s) {
  return s.substr(0, 3) == "\xEF\xBB\xBF" ? 3 : 0;
}

}  // namespace

class Parser {
 public:
  Parser(Document& doc, int max_depth) : doc_(doc), s_(doc.text_), max_depth_(max_depth) {
    i_ = bom_length(s_);
    doc_.checkpoints_.push_back({std::uint32_t(i_), pos_});
  }

  void parse_document() {
    skip_ws();
    parse_value(0);
    skip_ws();
    if (!at_end()) fail("unexpected " + describe() + " after the JSON value");
  }

 private:
  Document& doc_;
  std::string_view s_;
  std::size_t i_ = 0;
  Position pos_;
  int max_depth_;

  bool at_end() const { return i_ >= s_.size(); }
  unsigned char peek() const { return at_end() ? 0 : static_cast<unsigned char>(s_[i_]); }

  // Advances one byte, keeping line:column and a checkpoint every kCheckpointBytes.
  void bump() {
    detail::advance(pos_, peek());
    ++i_;
    if (i_ % kCheckpointBytes == 0) doc_.checkpoints_.push_back({std::uint32_t(i_), pos_});
  }

  [[noreturn]] void fail(std::string message) const { throw Failure{pos_, std::move(message)}; }
  [[noreturn]] void fail_at(Position p, std::string message) const { throw Failure{p, std::move(message)}; }

  std::uint32_t add(Type type, std::uint8_t flags = 0) {
    doc_.nodes_.push_back({std::uint32_t(i_), 0, type, flags});
    return std::uint32_t(doc_.nodes_.size() - 1);
  }

  std::string describe() const {
    if (at_end()) return "end of input";
    const unsigned char c = peek();
    char buf[32];
    if (c >= 0x20 && c < 0x7F) {
      std::snprintf(buf, sizeof buf, "character '%c'", c);
    } else {
      std::snprintf(buf, sizeof buf, "byte 0x%02X", c);
    }
    return buf;
  }

  // The same bookkeeping as bump(), in one tight loop: whitespace is most of many files.
  void skip_ws() {
    const std::size_t n = s_.size();
    while (i_ < n) {
      const char c = s_[i_];
      if (c == ' ' || c == '\t') {
        ++pos_.column;
      } else if (c == '\n') {
        ++pos_.line;
        pos_.column = 1;
      } else if (c != '\r') {
        break;
      }
      if (++i_ % kCheckpointBytes == 0) doc_.checkpoints_.push_back({std::uint32_t(i_), pos_});
    }
    if (peek() == '/') fail("comments are not allowed in JSON");
  }

  bool starts_with(std::string_view word) const { return s_.substr(i_, word.size()) == word; }

  void parse_value(int depth) {
    const unsigned char c = peek();
    if (c == '{' || c == '[') {
      if (depth >= max_depth_) fail("nesting deeper than " + std::to_string(max_depth_) + " levels");
      const std::uint32_t at = add(c == '{' ? Type::Object : Type::Array);
      if (c == '{') {
        parse_object(depth + 1);
      } else {
        parse_array(depth + 1);
      }
      doc_.nodes_[at].extent = std::uint32_t(doc_.nodes_.size());
    } else if (c == '"') {
      parse_string();
    } else if (c == '-' || (c >= '0' && c <= '9')) {
      parse_number();
    } else if (starts_with("true")) {
      add(Type::Boolean, detail::kTrue);
      literal("true");
    } else if (starts_with("false")) {
      add(Type::Boolean);
      literal("false");
    } else if (starts_with("null")) {
      add(Type::Null);
      literal("null");
    } else if (c == '\'') {
      fail("strings must use double quotes");
    } else if (starts_with("NaN") || starts_with("Infinity")) {
      fail("NaN and Infinity are not JSON numbers");
    } else {
      fail("expected a value, got " + describe());
    }
  }

  bool literal(std::string_view word) {
    if (!starts_with(word)) return false;
    for (std::size_t k = 0; k < word.size(); ++k) bump();
    return true;
  }

  // The elements of an array or the members of an object, after its opening bracket: `item()` reads
  // one; they are separated by ',' and end with `close` (no trailing comma).
  template <typename Item>
  void parse_items(char close, const char* what, Item&& item) {
    const auto end = static_cast<unsigned char>(close);  // peek()'s type
    bump();                                              // [ or {
    skip_ws();
    if (peek() == end) {
      bump();
      return;
    }
    for (;;) {
      skip_ws();
      if (peek() == end) fail(std::string("trailing comma before '") + close + "'");
      item();
      skip_ws();
      if (peek() == ',') {
        bump();
      } else if (peek() == end) {
        bump();
        return;
      } else {
        fail(std::string("expected ',' or '") + close + "' after " + what + ", got " + describe());
      }
    }
  }

  void parse_array(int depth) {
    parse_items(']', "an array element", [&] { parse_value(depth); });
  }

  void parse_object(int depth) {
    parse_items('}', "an object member", [&] {
      if (peek() != '"') {
        fail(peek() == '\'' ? "strings must use double quotes"
                            : "expected a string key in double quotes, got " + describe());
      }
      const std::uint32_t key = parse_string();
      skip_ws();
      if (peek() != ':') {
        const Value k(&doc_, key);
        fail("expected ':' after the key \"" + k.text() + "\", got " + describe());
      }
      bump();
      skip_ws();
      parse_value(depth);
    });
  }

  void parse_number() {
    const std::uint32_t at = add(Type::Number);
    const Position start_pos = pos_;
    const std::size_t start = i_;
    auto digits = [&] {
      std::size_t n = 0;
      while (peek() >= '0' && peek() <= '9') {
        bump();
        ++n;
      }
      return n;
    };
    if (peek() == '-') bump();
    if (peek() == '0') {
      bump();
      if (peek() >= '0' && peek() <= '9') fail_at(start_pos, "numbers must not have leading zeros");
    } else if (digits() == 0) {
      fail(starts_with("Infinity") ? "NaN and Infinity are not JSON numbers" : "expected a digit after '-'");
    }
    if (peek() == '.') {
      bump();
      if (digits() == 0) fail("expected a digit after the decimal point");
    }
    if (peek() == 'e' || peek() == 'E') {
      bump();
      if (peek() == '+' || peek() == '-') bump();
      if (digits() == 0) fail("expected a digit in the exponent");
    }
    detail::Node& n = doc_.nodes_[at];
    n.extent = std::uint32_t(i_ - start);
    double v;
    const auto r = std::from_chars(s_.data() + start, s_.data() + i_, v);
    if (r.ec == std::errc::result_out_of_range) n.flags |= detail::kOutOfRange;
  }

  std::uint32_t hex4() {
    std::uint32_t v = 0;
    for (int k = 0; k < 4; ++k) {
      const unsigned char c = peek();
      int d;
      if (c >= '0' && c <= '9') {
        d = c - '0';
      } else if (c >= 'a' && c <= 'f') {
        d = c - 'a' + 10;
      } else if (c >= 'A' && c <= 'F') {
        d = c - 'A' + 10;
      } else {
        fail("expected 4 hex digits after \\u");
      }
      v = v * 16 + static_cast<std::uint32_t>(d);
      bump();
    }
    return v;
  }

  void parse_escape() {
    const Position esc = pos_;
    bump();  // backslash
    const unsigned char c = peek();
    if (std::string_view("\"\\/bfnrtu").find(char(c)) == std::string_view::npos || c == 0)
      fail_at(esc, "invalid escape sequence in string");
    bump();
    if (c != 'u') return;
    const std::uint32_t cp = hex4();
    if (cp >= 0xDC00 && cp <= 0xDFFF) fail_at(esc, "unpaired UTF-16 surrogate in \\u escape");
    if (cp >= 0xD800 && cp <= 0xDBFF) {
      if (!starts_with("\\u")) fail_at(esc, "unpaired UTF-16 surrogate in \\u escape");
      bump();
      bump();
      const std::uint32_t lo = hex4();
      if (lo < 0xDC00 || lo > 0xDFFF) fail_at(esc, "unpaired UTF-16 surrogate in \\u escape");
    }
  }

  // Checks one raw UTF-8 sequence, rejecting overlong forms, surrogates and code points > U+10FFFF.
  void check_utf8() {
    const unsigned char c = peek();
    int extra;
    std::uint32_t cp, min;
    if (c >= 0xC2 && c <= 0xDF) {
      extra = 1, cp = c & 0x1F, min = 0x80;
    } else if (c >= 0xE0 && c <= 0xEF) {
      extra = 2, cp = c & 0x0F, min = 0x800;
    } else if (c >= 0xF0 && c <= 0xF4) {
      extra = 3, cp = c & 0x07, min = 0x10000;
    } else {
      fail("invalid UTF-8 in string");
    }
    const Position p = pos_;
    bump();
    for (int k = 0; k < extra; ++k) {
      if ((peek() & 0xC0) != 0x80) fail_at(p, "invalid UTF-8 in string");
      cp = (cp << 6) | (peek() & 0x3F);
      bump();
    }
    if (cp < min || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) fail_at(p, "invalid UTF-8 in string");
  }

  // Checks one string and records it; the text is decoded only when someone asks for it.
  std::uint32_t parse_string() {
    const std::uint32_t at = add(Type::String);
    const Position open = pos_;
    bump();  // opening quote
    const std::size_t body = i_;
    bool escaped = false;
    for (;;) {
      if (at_end()) fail_at(open, "unterminated string");
      const unsigned char c = peek();
      if (c == '"') {
        detail::Node& n = doc_.nodes_[at];
        n.extent = std::uint32_t(i_ - body);
        if (escaped) n.flags |= detail::kEscaped;
        bump();
        return at;
      }
      if (c == '\\') {
        parse_escape();
        escaped = true;
      } else if (c < 0x20) {
        fail(c == '\n' ? "unterminated string (raw newline inside a string)"
                       : "control character in string (escape it)");
      } else if (c < 0x80) {
        bump();
      } else {
        check_utf8();
      }
    }
  }
};

ParseResult parse(std::string_view text, int max_depth) {
  ParseResult r;
  if (text.size() >= 0xFFFFFFFFu) {
    r.error = SyntaxError{{1, 1}, "the text is 4 GiB or larger (the limit of this reader)"};
    return r;
  }
  Document doc(text);
  try {
    Parser p(doc, max_depth);
    p.parse_document();
  } catch (const Failure& f) {
    r.error = SyntaxError{f.pos, f.message};
    return r;
  }
  r.document.emplace(std::move(doc));
  return r;
}

std::optional<Type> leading_type(std::string_view text, Position& pos) {
  pos = Position{};
  std::size_t i = bom_length(text);
  while (i < text.size() && (text[i] == ' ' || text[i] == '\t' || text[i] == '\n' || text[i] == '\r'))
    detail::advance(pos, static_cast<unsigned char>(text[i++]));
  if (i == text.size()) return std::nullopt;
  const char c = text[i];
  if (c == '{') return Type::Object;
  if (c == '[') return Type::Array;
  if (c == '"') return Type::String;
  if (c == '-' || (c >= '0' && c <= '9')) return Type::Number;
  if (c == 't' || c == 'f') return Type::Boolean;
  if (c == 'n') return Type::Null;
  return std::nullopt;
}

}  // namespace qs::io::json
