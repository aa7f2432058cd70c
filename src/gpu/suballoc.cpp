#include "gpu/suballoc.h"

#include <algorithm>

namespace qs::gpu {
namespace {

std::uint64_t align_up(std::uint64_t v, std::uint64_t a) {
  return (v + a - 1) & ~(a - 1);
}

// True when the last byte of `lower` and the first byte at `offset` lie on one granularity page.
bool same_page(std::uint64_t lower_end, std::uint64_t offset, std::uint64_t g) {
  return (lower_end - 1) / g == offset / g;
}

}  // namespace

std::optional<std::uint64_t> find_place(const BlockRanges& b, const PlaceRequest& r) {
  if (r.size == 0 || r.size > b.capacity) return std::nullopt;
  const std::uint64_t g = std::max<std::uint64_t>(r.granularity, 1);
  std::uint64_t start = 0;  // the end of the range below the gap being tried
  const SubRange* below = nullptr;
  for (std::size_t i = 0; i <= b.used.size(); ++i) {
    const SubRange* above = i < b.used.size() ? &b.used[i] : nullptr;
    std::uint64_t offset = align_up(start, std::max<std::uint64_t>(r.alignment, 1));
    if (below && below->kind != r.kind && same_page(start, offset, g)) offset = align_up(offset, g);
    const std::uint64_t limit = above ? above->offset : b.capacity;
    const bool fits = offset <= limit && r.size <= limit - offset;
    const bool clash = above && above->kind != r.kind && same_page(offset + r.size, above->offset, g);
    if (fits && !clash) return offset;
    if (above) start = above->offset + above->size, below = above;
  }
  return std::nullopt;
}

void insert_range(BlockRanges& b, const SubRange& range) {
  const auto at = std::lower_bound(b.used.begin(), b.used.end(), range.offset,
                                   [](const SubRange& s, std::uint64_t o) { return s.offset < o; });
  b.used.insert(at, range);
}

bool erase_range(BlockRanges& b, std::uint64_t offset) {
  const auto at = std::lower_bound(b.used.begin(), b.used.end(), offset,
                                   [](const SubRange& s, std::uint64_t o) { return s.offset < o; });
  if (at == b.used.end() || at->offset != offset) return false;
  b.used.erase(at);
  return true;
}

std::uint64_t used_bytes(const BlockRanges& b) {
  std::uint64_t n = 0;
  for (const SubRange& s : b.used) n += s.size;
  return n;
}

}  // namespace qs::gpu
