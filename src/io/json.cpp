#include "io/json.h"

#include <charconv>
#include <cstdint>
#include <cstdio>
#include <utility>

namespace qs::io::json {

const Member* Value::find(std::string_view key) const {
  for (const Member& m : members) {
    if (m.key == key) return &m;
  }
  return nullptr;
}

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

namespace {

// Thrown inside the parser only; parse() turns it into a SyntaxError.
struct Failure {
  Position pos;
  std::string message;
};

class Parser {
 public:
  Parser(std::string_view s, int max_depth) : s_(s), max_depth_(max_depth) {
    if (s_.substr(0, 3) == "\xEF\xBB\xBF") i_ = 3;  // UTF-8 byte-order mark
  }

  Value parse_document() {
    skip_ws();
    Value v = parse_value(0);
    skip_ws();
    if (!at_end()) fail("unexpected " + describe() + " after the JSON value");
    return v;
  }

 private:
  std::string_view s_;
  std::size_t i_ = 0;
  Position pos_;
  int max_depth_;

  bool at_end() const { return i_ >= s_.size(); }
  unsigned char peek() const { return at_end() ? 0 : static_cast<unsigned char>(s_[i_]); }

  // Advances one byte, keeping line:column (columns count code points: continuation bytes don't).
  void bump() {
    const unsigned char c = peek();
    ++i_;
    if (c == '\n') {
      ++pos_.line;
      pos_.column = 1;
    } else if ((c & 0xC0) != 0x80 && c != '\r') {
      ++pos_.column;
    }
  }

  [[noreturn]] void fail(std::string message) const { throw Failure{pos_, std::move(message)}; }
  [[noreturn]] void fail_at(Position p, std::string message) const { throw Failure{p, std::move(message)}; }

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

  void skip_ws() {
    for (;;) {
      const unsigned char c = peek();
      if (c == ' ' || c == '\t' || c == '\n' || c == '\r') {
        bump();
      } else if (c == '/' && !at_end()) {
        fail("comments are not allowed in JSON");
      } else {
        return;
      }
    }
  }

  bool starts_with(std::string_view word) const { return s_.substr(i_, word.size()) == word; }

  Value parse_value(int depth) {
    Value v;
    v.pos = pos_;
    const unsigned char c = peek();
    if (c == '{' || c == '[') {
      if (depth >= max_depth_) fail("nesting deeper than " + std::to_string(max_depth_) + " levels");
      if (c == '{') {
        parse_object(v, depth + 1);
      } else {
        parse_array(v, depth + 1);
      }
    } else if (c == '"') {
      v.type = Type::String;
      v.text = parse_string();
    } else if (c == '-' || (c >= '0' && c <= '9')) {
      parse_number(v);
    } else if (literal("true")) {
      v.type = Type::Boolean;
      v.boolean = true;
    } else if (literal("false")) {
      v.type = Type::Boolean;
    } else if (literal("null")) {
      v.type = Type::Null;
    } else if (c == '\'') {
      fail("strings must use double quotes");
    } else if (starts_with("NaN") || starts_with("Infinity")) {
      fail("NaN and Infinity are not JSON numbers");
    } else {
      fail("expected a value, got " + describe());
    }
    return v;
  }

  bool literal(std::string_view word) {
    if (!starts_with(word)) return false;
    for (std::size_t k = 0; k < word.size(); ++k) bump();
    return true;
  }

  void parse_array(Value& v, int depth) {
    v.type = Type::Array;
    bump();  // [
    skip_ws();
    if (peek() == ']') {
      bump();
      return;
    }
    for (;;) {
      skip_ws();
      if (peek() == ']') fail("trailing comma before ']'");
      v.items.push_back(parse_value(depth));
      skip_ws();
      if (peek() == ',') {
        bump();
      } else if (peek() == ']') {
        bump();
        return;
      } else {
        fail("expected ',' or ']' after an array element, got " + describe());
      }
    }
  }

  void parse_object(Value& v, int depth) {
    v.type = Type::Object;
    bump();  // {
    skip_ws();
    if (peek() == '}') {
      bump();
      return;
    }
    for (;;) {
      skip_ws();
      if (peek() == '}') fail("trailing comma before '}'");
      if (peek() != '"') {
        fail(peek() == '\'' ? "strings must use double quotes"
                            : "expected a string key in double quotes, got " + describe());
      }
      Member m;
      m.key_pos = pos_;
      m.key = parse_string();
      skip_ws();
      if (peek() != ':') fail("expected ':' after the key \"" + m.key + "\", got " + describe());
      bump();
      skip_ws();
      m.value = parse_value(depth);
      v.members.push_back(std::move(m));
      skip_ws();
      if (peek() == ',') {
        bump();
      } else if (peek() == '}') {
        bump();
        return;
      } else {
        fail("expected ',' or '}' after an object member, got " + describe());
      }
    }
  }

  void parse_number(Value& v) {
    v.type = Type::Number;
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
    v.text = std::string(s_.substr(start, i_ - start));
    const char* first = v.text.data();
    const auto r = std::from_chars(first, first + v.text.size(), v.number);
    if (r.ec == std::errc::result_out_of_range) v.out_of_range = true;
  }

  static void append_utf8(std::string& out, std::uint32_t cp) {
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

  void parse_escape(std::string& out) {
    const Position esc = pos_;
    bump();  // backslash
    const unsigned char c = peek();
    const char* simple = nullptr;
    switch (c) {
      case '"':
        simple = "\"";
        break;
      case '\\':
        simple = "\\";
        break;
      case '/':
        simple = "/";
        break;
      case 'b':
        simple = "\b";
        break;
      case 'f':
        simple = "\f";
        break;
      case 'n':
        simple = "\n";
        break;
      case 'r':
        simple = "\r";
        break;
      case 't':
        simple = "\t";
        break;
      case 'u':
        break;
      default:
        fail_at(esc, "invalid escape sequence in string");
    }
    bump();
    if (simple) {
      out += simple;
      return;
    }
    std::uint32_t cp = hex4();
    if (cp >= 0xDC00 && cp <= 0xDFFF) fail_at(esc, "unpaired UTF-16 surrogate in \\u escape");
    if (cp >= 0xD800 && cp <= 0xDBFF) {
      if (!starts_with("\\u")) fail_at(esc, "unpaired UTF-16 surrogate in \\u escape");
      bump();
      bump();
      const std::uint32_t lo = hex4();
      if (lo < 0xDC00 || lo > 0xDFFF) fail_at(esc, "unpaired UTF-16 surrogate in \\u escape");
      cp = 0x10000 + ((cp - 0xD800) << 10) + (lo - 0xDC00);
    }
    append_utf8(out, cp);
  }

  // Copies one raw UTF-8 sequence, rejecting overlong forms, surrogates and code points > U+10FFFF.
  void copy_utf8(std::string& out) {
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
    const std::size_t start = i_;
    bump();
    for (int k = 0; k < extra; ++k) {
      if ((peek() & 0xC0) != 0x80) fail_at(p, "invalid UTF-8 in string");
      cp = (cp << 6) | (peek() & 0x3F);
      bump();
    }
    if (cp < min || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) fail_at(p, "invalid UTF-8 in string");
    out.append(s_.substr(start, i_ - start));
  }

  std::string parse_string() {
    const Position open = pos_;
    bump();  // opening quote
    std::string out;
    for (;;) {
      if (at_end()) fail_at(open, "unterminated string");
      const unsigned char c = peek();
      if (c == '"') {
        bump();
        return out;
      }
      if (c == '\\') {
        parse_escape(out);
      } else if (c < 0x20) {
        fail(c == '\n' ? "unterminated string (raw newline inside a string)"
                       : "control character in string (escape it)");
      } else if (c < 0x80) {
        out += static_cast<char>(c);
        bump();
      } else {
        copy_utf8(out);
      }
    }
  }
};

}  // namespace

ParseResult parse(std::string_view text, int max_depth) {
  ParseResult r;
  try {
    Parser p(text, max_depth);
    r.value = p.parse_document();
  } catch (const Failure& f) {
    r.error = SyntaxError{f.pos, f.message};
  }
  return r;
}

}  // namespace qs::io::json
