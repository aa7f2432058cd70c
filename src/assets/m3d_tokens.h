// The .m3d reader's tokenizer (m3d_loader.cpp, m3d_skeleton.cpp): whitespace-separated tokens (LF or
// CRLF), the line of the last token for messages, labels checked by name, numbers that must be finite,
// and counts checked against the bytes left before anything is allocated.
#pragma once

#include <charconv>
#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>
#include <system_error>

#include "assets/mesh.h"

namespace qs::assets::m3d {

class Tokens {
 public:
  Tokens(std::string_view text, const std::string& name) : text_(text), name_(name) {}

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

  float number(const std::string& what) {
    std::string_view t = next();
    if (t.size() > 1 && t[0] == '+') t.remove_prefix(1);  // from_chars takes no leading '+'
    float v = 0.0f;
    const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (t.empty() || ec != std::errc() || end != t.data() + t.size())
      fail("expected a number for " + what + ", found " + describe(t));
    if (!std::isfinite(v)) fail("expected a finite number for " + what + ", found " + describe(t));
    return v;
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
  static bool is_space(char c) {
    return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v';
  }
  std::string_view text_;
  const std::string& name_;
  std::size_t pos_ = 0;
  std::size_t line_ = 1, token_line_ = 1;
};

}  // namespace qs::assets::m3d

// The sections after the triangles (m3d_skeleton.cpp), shared with m3d_loader.cpp.
#include <vector>

#include <glm/mat4x4.hpp>

#include "anim/skeleton.h"

namespace qs::assets::m3d {

struct Bones {
  std::vector<glm::mat4> offsets;  // column-vector inverse binds (the file's rows as columns)
  std::vector<int> parents;
};
// BoneOffsets and BoneHierarchy for `count` bones (count ≤ anim::kMaxJoints, checked by the caller).
Bones read_bones(Tokens& tok, std::size_t count);
// AnimationClips: `clips` clips (≤ kMaxM3dClips) of one clip per bone each.
std::vector<anim::SkeletalAnimation> read_clips(Tokens& tok, std::uint64_t clips, std::size_t bones);

}  // namespace qs::assets::m3d
