// A zlib stream (RFC 1950) of one dynamic-Huffman deflate block (RFC 1951) whose only matches are runs
// of one byte (distance 1): Huffman coding without a match search. It is the PNG encoder's fast path
// for frame sequences (media/png_encode.h), where encoding has to keep up with the render loop on the
// same two cores: several times faster than libdeflate's fastest level on rendered frames, files a few
// per cent larger (bench/media_bench.cpp measures both on the same rows; figures in docs/performance.md).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace qs::media {

// Compresses `size` bytes (any size, 0 included). Every zlib inflater reads the result back to exactly
// the input. Throws std::bad_alloc only.
std::vector<std::uint8_t> zlib_compress_runs(const std::uint8_t* data, std::size_t size);

// The same for one image after another (a sequence's frames), row by row: the stream of `rows` rows
// of `row_bytes` bytes each (contiguous at `data`) is appended to `out` (its bytes before are kept, so
// a PNG encoder writes it in place). No run crosses from one row into the next, so a row's tokens
// depend on its bytes alone and are kept for the next call: a row whose changed[r] is 0 must hold the
// same bytes as in the last call, and is not scanned again. Rows past changed's end, and every row
// when the shape differs from the last call's, are scanned.
class RunDeflater {
 public:
  void append_zlib(const std::uint8_t* data, std::size_t row_bytes, std::size_t rows,
                   const std::vector<std::uint8_t>& changed, std::vector<std::uint8_t>& out);

 private:
  std::vector<std::uint16_t> tokens_;  // row r's at r * row_bytes_
  std::vector<std::size_t> count_;     // tokens in each row
  std::vector<std::uint64_t> freq_;    // each token's count over all rows
  std::size_t row_bytes_ = 0, rows_ = 0;
};

// Huffman code lengths of at most `max_bits` bits for `count` symbols, from their frequencies: a
// complete prefix code over the symbols with non-zero frequency (and, when fewer than two have one,
// over symbols 0 and 1 as well, since a deflate decoder needs at least two codes). Exposed for tests.
// Requires count >= 2 and 2^max_bits >= count.
void huffman_code_lengths(const std::uint64_t* freq, int count, int max_bits, std::uint8_t* lengths);

}  // namespace qs::media
