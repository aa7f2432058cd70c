#include "base/format_number.h"

#include <algorithm>
#include <charconv>

namespace qs::base {

namespace {

// Longer than any result: 40 digits, a sign, a point and "e-308" in the general form; the shortest
// double is at most 24 characters.
constexpr std::size_t kBuffer = 64;
constexpr int kMaxDigits = 40;

template <typename T>
std::string shortest_text(T v) {
  char buf[kBuffer];
  const std::to_chars_result r = std::to_chars(buf, buf + kBuffer, v);
  return std::string(buf, r.ptr);
}

}  // namespace

std::string shortest(float v) {
  return shortest_text(v);
}

std::string shortest(double v) {
  return shortest_text(v);
}

std::string significant(double v, int digits) {
  std::string out;
  append_significant(out, v, digits);
  return out;
}

void append_significant(std::string& out, double v, int digits) {
  char buf[kBuffer];
  const std::to_chars_result r =
      std::to_chars(buf, buf + kBuffer, v, std::chars_format::general, std::clamp(digits, 1, kMaxDigits));
  out.append(buf, r.ptr);
}

}  // namespace qs::base
