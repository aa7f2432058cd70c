// Run-only deflate (media/run_deflate.h): every stream inflates, with two inflaters that are not ours
// (zlib and libdeflate), to exactly the input; runs are found at every offset and of every length;
// the Huffman code lengths are complete prefix codes within their limit, and optimal where the limit
// does not bind.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <queue>
#include <random>
#include <vector>

#include <libdeflate.h>
#include <zlib.h>

#include "media/run_deflate.h"

namespace {

using Bytes = std::vector<std::uint8_t>;

// Inflates with zlib and with libdeflate; both must give `in` back.
void expect_round_trip(const Bytes& in, const char* what) {
  const Bytes z = qs::media::zlib_compress_runs(in.data(), in.size());
  Bytes back(in.size() + 1);
  uLongf n = back.size();
  ASSERT_EQ(uncompress(back.data(), &n, z.data(), z.size()), Z_OK) << what << ": zlib refuses the stream";
  back.resize(n);
  EXPECT_TRUE(back == in) << what << ": zlib inflates to other bytes";
  libdeflate_decompressor* d = libdeflate_alloc_decompressor();
  ASSERT_NE(d, nullptr);
  Bytes back2(in.size());
  std::size_t n2 = 0;
  const libdeflate_result r =
      libdeflate_zlib_decompress(d, z.data(), z.size(), back2.data(), back2.size(), &n2);
  libdeflate_free_decompressor(d);
  ASSERT_EQ(r, LIBDEFLATE_SUCCESS) << what << ": libdeflate refuses the stream";
  back2.resize(n2);
  EXPECT_TRUE(back2 == in) << what << ": libdeflate inflates to other bytes";
}

TEST(RunDeflate, EmptyAndTinyInputs) {
  expect_round_trip({}, "empty");
  expect_round_trip({7}, "one byte");
  expect_round_trip({0, 0}, "two equal bytes");
  expect_round_trip({5, 5, 5, 5}, "a literal and a run of three");
}

// Runs of every length from 1 to 600 (a deflate match is at most 258: longer runs are several), each
// starting at every offset within an 8-byte word (the scanner reads 8 bytes at a time).
TEST(RunDeflate, RunsOfEveryLengthAtEveryOffset) {
  for (std::size_t offset = 0; offset < 8; ++offset) {
    Bytes in(offset, 9);
    for (std::size_t len = 1; len <= 600; ++len) {
      in.insert(in.end(), len, static_cast<std::uint8_t>(len % 251));
      in.push_back(255);  // ends the run
    }
    expect_round_trip(in, "runs");
  }
}

// Row by row through one RunDeflater: rows marked unchanged keep their tokens from the last call, the
// others are scanned again; a new shape rescans everything. Every stream inflates to that call's bytes
// and equals a fresh deflater's (so the token counts kept across calls are right too).
TEST(RunDeflate, RowsReusedAcrossCalls) {
  constexpr std::size_t kRowBytes = 97, kRows = 12;
  std::mt19937 rng(99);
  Bytes rows(kRowBytes * kRows);
  for (std::size_t i = 0; i < rows.size(); ++i)
    rows[i] = static_cast<std::uint8_t>(i % 7 < 3 ? 0 : rng() % 5);
  qs::media::RunDeflater deflater;
  const auto round_trip = [&](const Bytes& in, std::size_t row_bytes, const Bytes& changed,
                              const char* what) {
    Bytes z;
    deflater.append_zlib(in.data(), row_bytes, in.size() / row_bytes, changed, z);
    Bytes back(in.size() + 1);
    uLongf n = back.size();
    ASSERT_EQ(uncompress(back.data(), &n, z.data(), z.size()), Z_OK) << what;
    back.resize(n);
    EXPECT_TRUE(back == in) << what << ": inflates to other bytes";
    Bytes fresh;  // what is reused must not show: the same stream as a new deflater's
    qs::media::RunDeflater().append_zlib(in.data(), row_bytes, in.size() / row_bytes, {}, fresh);
    EXPECT_TRUE(z == fresh) << what << ": differs from a fresh deflater's stream";
  };
  round_trip(rows, kRowBytes, {}, "first call");
  for (std::size_t r : {std::size_t{0}, std::size_t{5}, kRows - 1}) {
    std::fill_n(&rows[r * kRowBytes + 10], 40, static_cast<std::uint8_t>(r + 1));  // a run now
    Bytes changed(kRows, 0);
    changed[r] = 1;
    round_trip(rows, kRowBytes, changed, "one row changed");
  }
  round_trip(rows, kRowBytes, Bytes(kRows, 0), "nothing changed");
  round_trip(rows, kRowBytes * 2, Bytes(kRows / 2, 0), "another shape: all rows scanned though marked");
  const Bytes flat(kRowBytes * kRows, 42);
  round_trip(flat, kRowBytes, {}, "changed empty: all rows scanned");
}

TEST(RunDeflate, RandomBytesAndSmallAlphabets) {
  std::mt19937 rng(12345);
  for (int k = 0; k < 200; ++k) {
    Bytes in(rng() % 3000);
    const unsigned alphabet = k % 4 == 0 ? 256 : k % 4 == 1 ? 2 : k % 4 == 2 ? 3 : 17;
    for (auto& b : in) b = static_cast<std::uint8_t>(rng() % alphabet);
    expect_round_trip(in, "random");
  }
}

// A flat input becomes runs: a megabyte of one byte must shrink to a few kilobytes (a broken run finder
// would leave one literal per byte, over 100 kB).
TEST(RunDeflate, FlatInputCompresses) {
  const Bytes in(1 << 20, 42);
  expect_round_trip(in, "flat");
  EXPECT_LT(qs::media::zlib_compress_runs(in.data(), in.size()).size(), 4096u);
}

// Kraft sum over the used symbols, times 2^15: exactly 2^15 for a complete prefix code.
std::uint64_t kraft(const std::vector<std::uint8_t>& lengths) {
  std::uint64_t sum = 0;
  for (const std::uint8_t l : lengths)
    if (l) sum += std::uint64_t{1} << (15 - l);
  return sum;
}

// Huffman's optimal cost (sum of frequency x length) by the textbook priority-queue merge, and the depth
// of its deepest leaf.
struct Optimum {
  std::uint64_t cost = 0;
  int depth = 0;
};
Optimum optimum(const std::vector<std::uint64_t>& freq) {
  using Node = std::pair<std::uint64_t, int>;  // weight, depth of the subtree
  std::priority_queue<Node, std::vector<Node>, std::greater<>> q;
  for (const std::uint64_t f : freq)
    if (f) q.push({f, 0});
  Optimum o;
  while (q.size() > 1) {
    const Node a = q.top();
    q.pop();
    const Node b = q.top();
    q.pop();
    o.cost += a.first + b.first;
    q.push({a.first + b.first, std::max(a.second, b.second) + 1});
  }
  o.depth = q.top().second;
  return o;
}

std::uint64_t cost(const std::vector<std::uint64_t>& freq, const std::vector<std::uint8_t>& lengths) {
  std::uint64_t c = 0;
  for (std::size_t s = 0; s < freq.size(); ++s) c += freq[s] * lengths[s];
  return c;
}

std::vector<std::uint8_t> lengths_of(const std::vector<std::uint64_t>& freq, int max_bits) {
  std::vector<std::uint8_t> lengths(freq.size(), 99);
  qs::media::huffman_code_lengths(freq.data(), static_cast<int>(freq.size()), max_bits, lengths.data());
  return lengths;
}

// Fibonacci frequencies make Huffman's tree as deep as it gets (n - 1 for n symbols): the limit binds.
TEST(HuffmanCodeLengths, DeepTreesAreLimitedAndStayComplete) {
  for (const int max_bits : {7, 15}) {
    std::vector<std::uint64_t> freq(max_bits == 7 ? 19 : 40);
    freq[0] = freq[1] = 1;
    for (std::size_t s = 2; s < freq.size(); ++s) freq[s] = freq[s - 1] + freq[s - 2];
    const std::vector<std::uint8_t> lengths = lengths_of(freq, max_bits);
    for (std::size_t s = 0; s < freq.size(); ++s) {
      EXPECT_GE(lengths[s], 1) << "symbol " << s;
      EXPECT_LE(lengths[s], max_bits) << "symbol " << s;
      if (s > 0) {
        EXPECT_LE(lengths[s], lengths[s - 1]) << "a more frequent symbol got a longer code";
      }
    }
    EXPECT_EQ(kraft(lengths), std::uint64_t{1} << 15) << "not a complete prefix code";
  }
}

// Where Huffman's own tree is at most 15 deep the limit must change nothing: the cost is optimal. Where
// it is deeper (a rare symbol among frequent ones) the limited code costs a little more, never less.
TEST(HuffmanCodeLengths, OptimalWhereTheLimitDoesNotBind) {
  std::mt19937 rng(7);
  int unbound = 0;
  for (int k = 0; k < 200; ++k) {
    std::vector<std::uint64_t> freq(286);
    for (auto& f : freq) f = rng() % 4 == 0 ? 0 : 1 + rng() % (k % 2 ? 100000 : 30);
    if (k % 10 == 9) freq[256] = 1;  // an end-of-block code among frequent literals: the limit binds
    const std::vector<std::uint8_t> lengths = lengths_of(freq, 15);
    EXPECT_EQ(kraft(lengths), std::uint64_t{1} << 15);
    for (std::size_t s = 0; s < freq.size(); ++s) EXPECT_EQ(lengths[s] == 0, freq[s] == 0) << "symbol " << s;
    const Optimum best = optimum(freq);
    if (best.depth <= 15) {
      ++unbound;
      EXPECT_EQ(cost(freq, lengths), best.cost) << "case " << k;
    } else {
      EXPECT_GE(cost(freq, lengths), best.cost) << "case " << k;
      EXPECT_LT(cost(freq, lengths), best.cost + best.cost / 1000) << "case " << k;
    }
  }
  EXPECT_GT(unbound, 100) << "too few cases test optimality";
  EXPECT_LT(unbound, 200) << "no case makes the limit bind";
}

// A decoder needs two codes: one used symbol is paired with symbol 0 or 1, none gives 0 and 1.
TEST(HuffmanCodeLengths, FewerThanTwoSymbolsGiveTwoOneBitCodes) {
  std::vector<std::uint64_t> freq(30, 0);
  EXPECT_EQ(lengths_of(freq, 15), (std::vector<std::uint8_t>{1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
                                                             0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0}));
  freq[0] = 5;
  EXPECT_EQ(lengths_of(freq, 15)[0], 1);
  EXPECT_EQ(lengths_of(freq, 15)[1], 1);
  freq[0] = 0, freq[9] = 5;
  const std::vector<std::uint8_t> l = lengths_of(freq, 15);
  EXPECT_EQ(l[9], 1);
  EXPECT_EQ(l[0], 1);
  EXPECT_EQ(std::accumulate(l.begin(), l.end(), 0), 2);
}

}  // namespace
