// Whitespace-separated tokens for the line-oriented text formats (Luna's skull.txt, skull_txt.cpp, and
// .m3d, m3d_loader.cpp): LF or CRLF, the line of the last token for messages, labels checked by name,
// numbers (finite, or any for a reader that checks later), and counts checked against the bytes left
// before anything is allocated.
#pragma once

#include <charconv>
#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>
#include <system_error>

#include "assets/mesh.h"

namespace qs::assets {

class TextTokens {
 public:
  TextTokens(std::string_view text, const std::string& name) : text_(text), name_(name) {}

  // Next token; empty at the end of the file.
  std::string_view next() {
    while (pos_ < text_.size() && is_space(text_[pos_])) {
      if (text_[pos_] == '\n') ++line_;
      ++pos_;
    }
    token_line_ = line_;
    const std::size_t start = pos_;
    while (pos_ < text_.size() && !is_space(text_[pos_])) ++pos_;
    return text_.substr(start, pos_ - start);
  }
  // The next token without consuming it.
  std::string_view peek() {
    const std::size_t pos = pos_, line = line_, token_line = token_line_;
    const std::string_view t = next();
    pos_ = pos, line_ = line, token_line_ = token_line;
    return t;
  }
  std::size_t remaining() const { return text_.size() - pos_; }
  std::size_t size() const { return text_.size(); }  // the whole file
  const std::string& name() const { return name_; }

  [[noreturn]] void fail(const std::string& what) const { fail_at(token_line_, what); }
  [[noreturn]] void fail_at(std::size_t line, const std::string& what) const {
    throw LoadError(name_ + ": line " + std::to_string(line) + ": " + what);
  }
  std::size_t line() const { return token_line_; }  // the line of the last token read
  static std::string describe(std::string_view t) {
    return t.empty() ? std::string("end of file") : "'" + std::string(t.substr(0, 40)) + "'";
  }
  // The next token must be `word` (a label such as "Position:"); `where` says what it belongs to.
  void expect(std::string_view word, const std::string& where) {
    const std::string_view t = next();
    if (t != word) fail("expected '" + std::string(word) + "' " + where + ", found " + describe(t));
  }

  // A number that must be finite.
  float number(const std::string& what) {
    std::string_view t = next();
    const float v = parse_float(t, what);
    if (!std::isfinite(v)) fail("expected a finite number for " + what + ", found " + describe(t));
    return v;
  }
  // A number that may be NaN or infinite (from_chars reads "nan" and "inf"), for a reader that checks
  // finiteness later with its own message (skull_txt: finalize_mesh's "non-finite position").
  float any_number(const std::string& what) {
    std::string_view t = next();
    return parse_float(t, what);
  }
  std::int64_t integer(const std::string& what) {
    const std::string_view t = next();
    std::int64_t v = 0;
    const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (t.empty() || ec != std::errc() || end != t.data() + t.size())
      fail("expected an integer for " + what + ", found " + describe(t));
    return v;
  }
  std::uint64_t count(const std::string& what) {
    const std::string_view t = next();
    std::uint64_t v = 0;
    const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (t.empty() || ec != std::errc() || end != t.data() + t.size())
      fail("expected a non-negative integer for " + what + ", found " + describe(t));
    return v;
  }
  // `n` entries of at least `min_bytes` each must fit in what is left of the file: a count that lies is
  // refused before it is allocated.
  void check_fits(std::uint64_t n, std::size_t min_bytes, const std::string& what) const {
    if (n > remaining() / min_bytes)
      fail(what + " " + std::to_string(n) + " is more than the rest of the file can hold (" +
           std::to_string(remaining()) + " bytes, at least " + std::to_string(min_bytes) + " per entry)");
  }
  // A section title line: stars around `title` ("***Vertices***", or with spaces between).
  void section(std::string_view title) {
    std::string_view t = next();
    while (!t.empty() && t.find_first_not_of('*') == std::string_view::npos) t = next();
    std::string_view core = t;
    while (!core.empty() && core.front() == '*') core.remove_prefix(1);
    const bool closed = !core.empty() && core.back() == '*';
    while (!core.empty() && core.back() == '*') core.remove_suffix(1);
    if (core != title || t.front() != '*')
      fail("expected the section line '***" + std::string(title) + "***', found " + describe(t));
    const std::string_view after = peek();
    if (!closed && !after.empty() && after.find_first_not_of('*') == std::string_view::npos) next();
  }

 private:
  // `t` without a leading '+' (from_chars takes none) as a float; fails unless it is all one number.
  float parse_float(std::string_view& t, const std::string& what) const {
    if (t.size() > 1 && t[0] == '+') t.remove_prefix(1);
    float v = 0.0f;
    const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (t.empty() || ec != std::errc() || end != t.data() + t.size())
      fail("expected a number for " + what + ", found " + describe(t));
    return v;
  }
  static bool is_space(char c) {
    return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v';
  }
  std::string_view text_;
  const std::string& name_;
  std::size_t pos_ = 0;
  std::size_t line_ = 1, token_line_ = 1;
};

}  // namespace qs::assets
