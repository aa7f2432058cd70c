#include "io/suggest.h"

#include <algorithm>
#include <vector>

namespace qs::io {

namespace {
char lower(char c) {
  return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c;
}

template <class Names>
std::string closest_of(std::string_view word, const Names& candidates) {
  std::string best;
  std::size_t best_d = static_cast<std::size_t>(-1);
  for (std::string_view c : candidates) {
    const std::size_t d = edit_distance(word, c);
    if (d < best_d) best_d = d, best = std::string(c);
  }
  if (best_d <= 2 && 2 * best_d < std::max(word.size(), best.size())) return best;
  return "";
}
}  // namespace

std::size_t edit_distance(std::string_view a, std::string_view b) {
  // Field names are short; the keys of hostile files can be long, so cap the work.
  if (a.size() > 64 || b.size() > 64) return std::max(a.size(), b.size());
  const std::size_t n = a.size(), m = b.size();
  std::vector<std::size_t> d((n + 1) * (m + 1));
  auto at = [&](std::size_t i, std::size_t j) -> std::size_t& { return d[i * (m + 1) + j]; };
  for (std::size_t i = 0; i <= n; ++i) at(i, 0) = i;
  for (std::size_t j = 0; j <= m; ++j) at(0, j) = j;
  for (std::size_t i = 1; i <= n; ++i) {
    for (std::size_t j = 1; j <= m; ++j) {
      const std::size_t cost = lower(a[i - 1]) == lower(b[j - 1]) ? 0 : 1;
      at(i, j) = std::min({at(i - 1, j) + 1, at(i, j - 1) + 1, at(i - 1, j - 1) + cost});
      if (i > 1 && j > 1 && lower(a[i - 1]) == lower(b[j - 2]) && lower(a[i - 2]) == lower(b[j - 1])) {
        at(i, j) = std::min(at(i, j), at(i - 2, j - 2) + 1);
      }
    }
  }
  return at(n, m);
}

std::string closest_match(std::string_view word, std::initializer_list<std::string_view> candidates) {
  return closest_of(word, candidates);
}

std::string closest_match(std::string_view word, const std::vector<std::string>& candidates) {
  return closest_of(word, candidates);
}

}  // namespace qs::io
