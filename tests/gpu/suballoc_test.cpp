// Sub-range placement (gpu/suballoc.h) on plain structs, no device: first fit, alignment,
// bufferImageGranularity between linear and optimal neighbours, reuse of freed gaps, exhaustion.
#include <gtest/gtest.h>

#include "gpu/suballoc.h"

namespace {

using qs::gpu::BlockRanges;
using qs::gpu::find_place;
using qs::gpu::PlaceRequest;
using qs::gpu::ResourceKind;

constexpr ResourceKind kLinear = ResourceKind::kLinear;
constexpr ResourceKind kOptimal = ResourceKind::kOptimal;

// Places r and records it; -1 when it does not fit.
long long put(BlockRanges& b, const PlaceRequest& r) {
  const std::optional<std::uint64_t> at = find_place(b, r);
  if (!at) return -1;
  insert_range(b, {*at, r.size, r.kind});
  return static_cast<long long>(*at);
}

TEST(SubAlloc, FirstFitPacksAlignedRangesInOrder) {
  BlockRanges b{.capacity = 1024, .used = {}};
  EXPECT_EQ(put(b, {.size = 100, .alignment = 1}), 0);
  EXPECT_EQ(put(b, {.size = 10, .alignment = 64}), 128);  // 100 rounded up to 64
  EXPECT_EQ(put(b, {.size = 1, .alignment = 256}), 256);
  EXPECT_EQ(put(b, {.size = 20, .alignment = 4}), 100);  // the first gap (100..128) is large enough
  EXPECT_EQ(put(b, {.size = 20, .alignment = 4}), 140);  // the next one: after 128 + 10, aligned to 4
  EXPECT_EQ(qs::gpu::used_bytes(b), 151u);
  for (std::size_t i = 1; i < b.used.size(); ++i) EXPECT_LT(b.used[i - 1].offset, b.used[i].offset);
}

TEST(SubAlloc, EveryOffsetIsAMultipleOfItsAlignment) {
  BlockRanges b{.capacity = 1u << 20, .used = {}};
  for (std::uint64_t a = 1; a <= 4096; a *= 2) {
    const long long at = put(b, {.size = 3 * a + 1, .alignment = a});
    ASSERT_GE(at, 0);
    EXPECT_EQ(static_cast<std::uint64_t>(at) % a, 0u) << "alignment " << a;
  }
}

TEST(SubAlloc, OtherKindStartsOnTheNextGranularityPage) {
  BlockRanges b{.capacity = 1u << 16, .used = {}};
  EXPECT_EQ(put(b, {.size = 100, .alignment = 16, .kind = kLinear, .granularity = 1024}), 0);
  // An image after a buffer: same page (0..1023) is forbidden, so it goes to 1024.
  EXPECT_EQ(put(b, {.size = 100, .alignment = 16, .kind = kOptimal, .granularity = 1024}), 1024);
  // Another image packs tightly behind the first: same kind, same page allowed.
  EXPECT_EQ(put(b, {.size = 100, .alignment = 16, .kind = kOptimal, .granularity = 1024}), 1136);
  // A small buffer fits the gap below the images: it shares page 0 with the buffer, not the images'.
  EXPECT_EQ(put(b, {.size = 8, .alignment = 8, .kind = kLinear, .granularity = 1024}), 104);
  // One that would reach page 1 there goes after the images, on the next page.
  EXPECT_EQ(put(b, {.size = 1000, .alignment = 8, .kind = kLinear, .granularity = 1024}), 2048);
}

TEST(SubAlloc, GapWhoseEndSharesAPageWithTheOtherKindIsSkipped) {
  // A buffer of 1500 bytes at 64 ends at byte 1563, on page 1; the image above starts page 2: it fits.
  BlockRanges b{.capacity = 8192, .used = {}};
  insert_range(b, {0, 64, kLinear});
  insert_range(b, {2048, 64, kOptimal});
  EXPECT_EQ(put(b, {.size = 1000, .alignment = 1, .kind = kLinear, .granularity = 1024}), 64);
  // Here the image is on page 1 (1536): a buffer at 64 ending at 1063 would share it, so that gap is
  // skipped, and the next one starts right after the image, also on page 1, so it moves to page 2.
  BlockRanges c{.capacity = 8192, .used = {}};
  insert_range(c, {0, 64, kLinear});
  insert_range(c, {1536, 64, kOptimal});
  EXPECT_EQ(put(c, {.size = 1000, .alignment = 1, .kind = kLinear, .granularity = 1024}), 2048);
  // With granularity 1 (no constraint) the same request takes the first gap.
  BlockRanges d{.capacity = 8192, .used = {}};
  insert_range(d, {0, 64, kLinear});
  insert_range(d, {1536, 64, kOptimal});
  EXPECT_EQ(put(d, {.size = 1000, .alignment = 1, .kind = kLinear, .granularity = 1}), 64);
}

TEST(SubAlloc, FreedGapIsReused) {
  BlockRanges b{.capacity = 300, .used = {}};
  EXPECT_EQ(put(b, {.size = 100}), 0);
  EXPECT_EQ(put(b, {.size = 100}), 100);
  EXPECT_EQ(put(b, {.size = 100}), 200);
  EXPECT_EQ(put(b, {.size = 1}), -1);
  EXPECT_TRUE(erase_range(b, 100));
  EXPECT_EQ(put(b, {.size = 60}), 100);
  EXPECT_EQ(put(b, {.size = 40}), 160);
  EXPECT_EQ(put(b, {.size = 1}), -1);
}

TEST(SubAlloc, ExhaustionAndOversizeAreRefused) {
  BlockRanges b{.capacity = 256, .used = {}};
  EXPECT_EQ(put(b, {.size = 257}), -1);
  EXPECT_EQ(put(b, {.size = 0}), -1);
  EXPECT_EQ(put(b, {.size = 200, .alignment = 1}), 0);
  EXPECT_EQ(put(b, {.size = 50, .alignment = 64}), -1);  // 56 bytes left, but the aligned start is 256
  EXPECT_EQ(put(b, {.size = 56, .alignment = 8}), 200);
  EXPECT_EQ(put(b, {.size = 1}), -1);
}

TEST(SubAlloc, EraseOfAnUnknownOffsetIsReported) {
  BlockRanges b{.capacity = 256, .used = {}};
  EXPECT_EQ(put(b, {.size = 16}), 0);
  EXPECT_FALSE(erase_range(b, 8));
  EXPECT_TRUE(erase_range(b, 0));
  EXPECT_FALSE(erase_range(b, 0));  // a double free
  EXPECT_TRUE(b.used.empty());
}

}  // namespace
