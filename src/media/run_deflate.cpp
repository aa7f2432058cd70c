// Run-only deflate (see run_deflate.h). Two passes: the input becomes tokens (a literal byte, or a run
// of the previous byte: a match at distance 1) while their frequencies are counted; then one Huffman
// block is written from them. The output size is known exactly before the second pass, so the bit
// writer needs no bounds checks.
#include "media/run_deflate.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cstring>

#include <libdeflate.h>

namespace qs::media {
namespace {

constexpr int kLitLenSymbols = 286;  // 0-255 literals, 256 end of block, 257-285 lengths
constexpr int kDistSymbols = 30;
constexpr int kCodeLenSymbols = 19;
constexpr int kEndOfBlock = 256;
constexpr int kMinRun = 3, kMaxRun = 258;  // deflate's match lengths
// A token: a literal byte (0-255) or kRunToken + run length - kMinRun.
constexpr int kRunToken = 256;
constexpr int kTokens = kRunToken + kMaxRun - kMinRun + 1;

// RFC 1951 3.2.5: the length symbols' base lengths and extra bits.
constexpr std::array<int, 29> kLengthBase = {3,  4,  5,  6,  7,  8,  9,  10, 11,  13,  15,  17,  19,  23, 27,
                                             31, 35, 43, 51, 59, 67, 83, 99, 115, 131, 163, 195, 227, 258};
constexpr std::array<int, 29> kLengthExtra = {0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2,
                                              2, 3, 3, 3, 3, 4, 4, 4, 4, 5, 5, 5, 5, 0};
// RFC 1951 3.2.7: the order in which the code-length code's lengths are stored.
constexpr std::array<int, kCodeLenSymbols> kCodeLenOrder = {16, 17, 18, 0, 8,  7, 9,  6, 10, 5,
                                                            11, 4,  12, 3, 13, 2, 14, 1, 15};

// Index into kLengthBase of a run length (3..258).
int length_index(int run) {
  int i = 0;
  while (i + 1 < int(kLengthBase.size()) && kLengthBase[i + 1] <= run) ++i;
  return i;
}

unsigned reverse_bits(unsigned code, int bits) {
  unsigned r = 0;
  for (int i = 0; i < bits; ++i, code >>= 1) r = (r << 1) | (code & 1u);
  return r;
}

// RFC 1951 3.2.2: canonical codes from code lengths, bit-reversed because deflate writes a Huffman code
// from its most significant bit while the bit writer fills from the least significant one.
void canonical_codes(const std::uint8_t* lengths, int count, unsigned* codes) {
  std::array<unsigned, 16> bl_count{}, next{};
  for (int s = 0; s < count; ++s) ++bl_count[lengths[s]];
  bl_count[0] = 0;
  unsigned code = 0;
  for (int b = 1; b < 16; ++b) next[b] = code = (code + bl_count[b - 1]) << 1;
  for (int s = 0; s < count; ++s) codes[s] = lengths[s] ? reverse_bits(next[lengths[s]]++, lengths[s]) : 0;
}

// Fills a 64-bit buffer and stores all of it at each commit, moving on by the whole bytes filled: no
// branch per code. At most 56 bits are added between commits. The buffer it writes into is sized in
// advance plus 8 bytes of slack.
class BitWriter {
 public:
  explicit BitWriter(std::uint8_t* out) : out_(out) {}
  void add(std::uint64_t bits, int count) {
    buf_ |= bits << used_;
    used_ += count;
  }
  void commit() {
    store();
    out_ += used_ >> 3;
    buf_ >>= used_ & ~7;  // used_ < 64: the shift stays below 64
    used_ &= 7;
  }
  void put(std::uint64_t bits, int count) {  // count <= 56
    add(bits, count);
    commit();
  }
  std::uint8_t* flush() {  // the end of the written bytes
    store();
    return out_ + (used_ + 7) / 8;
  }

 private:
  void store() {
    if constexpr (std::endian::native == std::endian::little) {
      std::memcpy(out_, &buf_, sizeof buf_);
    } else {
      for (int i = 0; i < 8; ++i) out_[i] = static_cast<std::uint8_t>(buf_ >> (8 * i));
    }
  }
  std::uint8_t* out_;
  std::uint64_t buf_ = 0;
  int used_ = 0;  // bits of buf_ not yet moved past (< 8 after a commit)
};

// The input as tokens (see kRunToken), row by row, and each token's frequency over all rows.
struct Tokens {
  const std::uint16_t* list = nullptr;  // row r's tokens start at list + r * row_bytes
  const std::size_t* count = nullptr;   // tokens in row r
  std::size_t row_bytes = 0, rows = 0;
  const std::uint64_t* freq = nullptr;  // kTokens entries
};

std::uint64_t load64(const std::uint8_t* p) {
  std::uint64_t v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

// The length of the run of `b` starting at `p` (at most `max`), 8 bytes at a time where it can.
std::size_t run_length(const std::uint8_t* p, std::uint8_t b, std::size_t run, std::size_t max) {
  if constexpr (std::endian::native == std::endian::little) {
    const std::uint64_t bytes = b * 0x0101010101010101ull;
    while (run + 8 <= max) {
      const std::uint64_t x = load64(p + run) ^ bytes;
      if (x) return run + static_cast<std::size_t>(std::countr_zero(x) >> 3);
      run += 8;
    }
  }
  while (run < max && p[run] == b) ++run;
  return run;
}

// Where a run of 3 or more can start among in[i..i+5] (each byte equal to the one before it and the
// next two likewise), 8 input bytes at a time: bit 8k+7 is set when one starts at i+k. Needs i >= 1
// and i + 8 <= size.
std::uint64_t run_starts(const std::uint8_t* in, std::size_t i) {
  constexpr std::uint64_t kLow7 = 0x7f7f7f7f7f7f7f7full, kHigh = 0x8080808080808080ull;
  const std::uint64_t x = load64(in + i) ^ load64(in + i - 1);  // byte k zero: in[i+k] == in[i+k-1]
  const std::uint64_t zero = ~(((x & kLow7) + kLow7) | x) & kHigh;
  return zero & (zero >> 8) & (zero >> 16);
}

// One row's tokens into `out` (room for `size`), their frequencies added to `freq`; returns how many.
// The row's first byte is a literal: no run comes in from the row before.
std::size_t tokenize(const std::uint8_t* in, std::size_t size, std::uint16_t* out, std::uint64_t* freq) {
  std::uint16_t* const begin = out;
  const auto literal = [&](std::uint8_t b) {
    *out++ = b;
    ++freq[b];
  };
  const auto run = [&](std::size_t& i) {  // a run of in[i-1] of at least kMinRun starts at i
    const std::size_t n = run_length(in + i, in[i - 1], kMinRun, std::min<std::size_t>(kMaxRun, size - i));
    const auto token = static_cast<std::uint16_t>(kRunToken + n - kMinRun);
    *out++ = token;
    ++freq[token];
    i += n;
  };
  std::size_t i = 0;
  if (size) literal(in[i++]);
  if constexpr (std::endian::native == std::endian::little) {
    while (i + 8 <= size) {
      const std::uint64_t starts = run_starts(in, i);
      const std::size_t k = starts ? static_cast<std::size_t>(std::countr_zero(starts) >> 3) : 6;
      for (std::size_t j = 0; j < k; ++j) literal(in[i + j]);
      i += k;
      if (starts) run(i);
    }
  }
  while (i < size) {
    if (i + kMinRun <= size && in[i] == in[i - 1] && in[i + 1] == in[i] && in[i + 2] == in[i])
      run(i);
    else
      literal(in[i++]);
  }
  return static_cast<std::size_t>(out - begin);
}

// The code-length sequence (literal/length lengths then distance lengths) in the code-length alphabet:
// a symbol 0-15 is a length, 16 repeats the previous length 3-6 times, 17 and 18 are runs of zeros
// (3-10, 11-138). Each entry: the symbol, and the value of its extra bits.
struct CodeLenToken {
  std::uint8_t symbol, extra;
};
std::vector<CodeLenToken> code_length_tokens(const std::vector<std::uint8_t>& lengths) {
  std::vector<CodeLenToken> out;
  for (std::size_t i = 0; i < lengths.size();) {
    const std::uint8_t v = lengths[i];
    std::size_t run = 1;
    while (i + run < lengths.size() && lengths[i + run] == v) ++run;
    i += run;
    if (v == 0) {
      for (; run >= 11; run -= std::min<std::size_t>(run, 138))
        out.push_back({18, static_cast<std::uint8_t>(std::min<std::size_t>(run, 138) - 11)});
      if (run >= 3) out.push_back({17, static_cast<std::uint8_t>(run - 3)}), run = 0;
    } else {
      out.push_back({v, 0}), --run;
      for (; run >= 3; run -= std::min<std::size_t>(run, 6))
        out.push_back({16, static_cast<std::uint8_t>(std::min<std::size_t>(run, 6) - 3)});
    }
    for (; run > 0; --run) out.push_back({v, 0});
  }
  return out;
}

constexpr std::array<int, kCodeLenSymbols> code_length_extra_bits() {
  std::array<int, kCodeLenSymbols> e{};
  e[16] = 2, e[17] = 3, e[18] = 7;
  return e;
}
constexpr std::array<int, kCodeLenSymbols> kCodeLenExtra = code_length_extra_bits();

// Each token's bits as written: the literal's code, or the length code, its extra bits and the code of
// distance 1.
struct TokenCode {
  std::uint32_t bits;
  std::uint8_t count;
};

}  // namespace

void huffman_code_lengths(const std::uint64_t* freq, int count, int max_bits, std::uint8_t* lengths) {
  std::fill(lengths, lengths + count, std::uint8_t{0});
  std::vector<std::pair<std::uint64_t, int>> leaves;  // (frequency, symbol), least frequent first
  for (int s = 0; s < count; ++s)
    if (freq[s]) leaves.emplace_back(freq[s], s);
  if (leaves.size() < 2) {  // one code of one bit is not a complete code: pair it with symbol 0 or 1
    const int used = leaves.empty() ? 1 : leaves[0].second;
    lengths[used] = 1;
    lengths[used == 0 ? 1 : 0] = 1;
    return;
  }
  std::sort(leaves.begin(), leaves.end());
  // Huffman's tree by the two-queue method: leaves 0..m-1 in order, internal nodes m.. in the order made.
  const int m = static_cast<int>(leaves.size());
  std::vector<std::uint64_t> weight(2 * m - 1);
  std::vector<int> parent(2 * m - 1, 0);
  for (int k = 0; k < m; ++k) weight[k] = leaves[k].first;
  int next_leaf = 0, next_node = m;
  for (int node = m; node < 2 * m - 1; ++node) {
    int pair[2];
    for (int& child : pair)
      child = next_leaf < m && (next_node >= node || weight[next_leaf] <= weight[next_node]) ? next_leaf++
                                                                                             : next_node++;
    weight[node] = weight[pair[0]] + weight[pair[1]];
    parent[pair[0]] = parent[pair[1]] = node;
  }
  // Depths from the root down (a parent's index is above its children's); leaves deeper than max_bits
  // are counted at max_bits for now.
  std::vector<int> depth(2 * m - 1, 0);
  std::array<std::uint64_t, 16> bl_count{};
  for (int k = 2 * m - 3; k >= 0; --k) {
    depth[k] = depth[parent[k]] + 1;
    if (k < m) ++bl_count[std::min(depth[k], max_bits)];
  }
  // Clamping made the code over-full (Kraft sum > 1). Each step takes one leaf off the deepest level and
  // splits a shallower leaf into two one level down: the same number of leaves, the sum one unit
  // (2^-max_bits) smaller, until the code is complete again.
  std::uint64_t kraft = 0;
  for (int b = 1; b <= max_bits; ++b) kraft += bl_count[b] << (max_bits - b);
  for (; kraft > (std::uint64_t{1} << max_bits); --kraft) {
    --bl_count[max_bits];
    for (int b = max_bits - 1; b > 0; --b)
      if (bl_count[b]) {
        --bl_count[b];
        bl_count[b + 1] += 2;
        break;
      }
  }
  // The longest codes go to the least frequent symbols.
  int k = 0;
  for (int b = max_bits; b > 0; --b)
    for (std::uint64_t n = 0; n < bl_count[b]; ++n)
      lengths[leaves[k++].second] = static_cast<std::uint8_t>(b);
}

namespace {

// Literal/length and distance code lengths of the tokens, and the code-length code describing them.
struct BlockCodes {
  std::vector<std::uint8_t> lengths;  // literal/length lengths (nlit) then distance lengths (ndist)
  int nlit = 0, ndist = 0;
  std::vector<CodeLenToken> header;  // `lengths` in the code-length alphabet
  std::array<std::uint8_t, kCodeLenSymbols> cl_lengths{};
  int ncl = 0;  // code-length code lengths stored (in kCodeLenOrder)
  std::array<TokenCode, kTokens> token{};
  TokenCode end_of_block{};
};

BlockCodes block_codes(const Tokens& t) {
  std::array<std::uint64_t, kLitLenSymbols> lit_freq{};
  std::array<std::uint64_t, kDistSymbols> dist_freq{};
  for (int b = 0; b < 256; ++b) lit_freq[b] = t.freq[b];
  lit_freq[kEndOfBlock] = 1;
  for (int run = kMinRun; run <= kMaxRun; ++run) {
    lit_freq[257 + length_index(run)] += t.freq[kRunToken + run - kMinRun];
    dist_freq[0] += t.freq[kRunToken + run - kMinRun];
  }
  std::array<std::uint8_t, kLitLenSymbols> lit_len{};
  std::array<std::uint8_t, kDistSymbols> dist_len{};
  huffman_code_lengths(lit_freq.data(), kLitLenSymbols, 15, lit_len.data());
  huffman_code_lengths(dist_freq.data(), kDistSymbols, 15, dist_len.data());
  BlockCodes c;
  c.nlit = kLitLenSymbols, c.ndist = kDistSymbols;
  while (c.nlit > 257 && lit_len[c.nlit - 1] == 0) --c.nlit;
  while (c.ndist > 1 && dist_len[c.ndist - 1] == 0) --c.ndist;
  c.lengths.assign(lit_len.begin(), lit_len.begin() + c.nlit);
  c.lengths.insert(c.lengths.end(), dist_len.begin(), dist_len.begin() + c.ndist);
  c.header = code_length_tokens(c.lengths);
  std::array<std::uint64_t, kCodeLenSymbols> cl_freq{};
  for (const CodeLenToken& h : c.header) ++cl_freq[h.symbol];
  huffman_code_lengths(cl_freq.data(), kCodeLenSymbols, 7, c.cl_lengths.data());
  c.ncl = kCodeLenSymbols;
  while (c.ncl > 4 && c.cl_lengths[kCodeLenOrder[c.ncl - 1]] == 0) --c.ncl;

  std::array<unsigned, kLitLenSymbols> lit_code{};
  std::array<unsigned, kDistSymbols> dist_code{};
  canonical_codes(lit_len.data(), kLitLenSymbols, lit_code.data());
  canonical_codes(dist_len.data(), kDistSymbols, dist_code.data());
  for (int b = 0; b < 256; ++b) c.token[b] = {lit_code[b], lit_len[b]};
  for (int run = kMinRun; run <= kMaxRun; ++run) {
    const int li = length_index(run), sym = 257 + li;
    const std::uint32_t extra = static_cast<std::uint32_t>(run - kLengthBase[li]);
    const int n = lit_len[sym] + kLengthExtra[li];
    c.token[kRunToken + run - kMinRun] = {lit_code[sym] | extra << lit_len[sym] | dist_code[0] << n,
                                          static_cast<std::uint8_t>(n + dist_len[0])};
  }
  c.end_of_block = {lit_code[kEndOfBlock], lit_len[kEndOfBlock]};
  return c;
}

// The block's size in bits, exactly as write_block writes it.
std::uint64_t block_bits(const BlockCodes& c, const Tokens& t) {
  std::uint64_t bits = 3 + 5 + 5 + 4 + 3 * std::uint64_t(c.ncl) + c.end_of_block.count;
  for (const CodeLenToken& h : c.header) bits += c.cl_lengths[h.symbol] + kCodeLenExtra[h.symbol];
  for (int k = 0; k < kTokens; ++k) bits += t.freq[k] * c.token[k].count;
  return bits;
}

void write_block(const BlockCodes& c, const Tokens& t, BitWriter& w) {
  w.put(1, 1);  // BFINAL: the last block
  w.put(2, 2);  // BTYPE 2: dynamic Huffman codes
  w.put(static_cast<unsigned>(c.nlit - 257), 5);
  w.put(static_cast<unsigned>(c.ndist - 1), 5);
  w.put(static_cast<unsigned>(c.ncl - 4), 4);
  for (int k = 0; k < c.ncl; ++k) w.put(c.cl_lengths[kCodeLenOrder[k]], 3);
  std::array<unsigned, kCodeLenSymbols> cl_code{};
  canonical_codes(c.cl_lengths.data(), kCodeLenSymbols, cl_code.data());
  for (const CodeLenToken& h : c.header) {
    w.put(cl_code[h.symbol], c.cl_lengths[h.symbol]);
    if (kCodeLenExtra[h.symbol]) w.put(h.extra, kCodeLenExtra[h.symbol]);
  }
  // Two tokens per commit (a token's code is at most 15 + 5 + 15 bits: 7 + 2 x 35 would not fit, but a
  // literal's is at most 15 and a run's 15 + 5 + 1, as distance 1 is one of two 1-bit codes).
  BitWriter local = w;  // a local copy stays in registers: stores through w would alias it
  for (std::size_t r = 0; r < t.rows; ++r) {
    const std::uint16_t* list = t.list + r * t.row_bytes;
    const std::size_t n = t.count[r];
    std::size_t k = 0;
    for (; k + 2 <= n; k += 2) {
      const TokenCode& a = c.token[list[k]];
      const TokenCode& b = c.token[list[k + 1]];
      local.add(a.bits, a.count);
      local.add(b.bits, b.count);
      local.commit();
    }
    for (; k < n; ++k) local.put(c.token[list[k]].bits, c.token[list[k]].count);
  }
  w = local;
  w.put(c.end_of_block.bits, c.end_of_block.count);
}

}  // namespace

void RunDeflater::append_zlib(const std::uint8_t* data, std::size_t row_bytes, std::size_t rows,
                              const std::vector<std::uint8_t>& changed, std::vector<std::uint8_t>& out) {
  const bool same_shape = row_bytes == row_bytes_ && rows == rows_ && !freq_.empty();
  if (!same_shape) {
    row_bytes_ = row_bytes, rows_ = rows;
    tokens_.resize(row_bytes * rows);
    count_.assign(rows, 0);
    freq_.assign(kTokens, 0);
  }
  for (std::size_t r = 0; r < rows; ++r) {
    if (same_shape && r < changed.size() && !changed[r]) continue;  // the same bytes: the same tokens
    std::uint16_t* list = &tokens_[r * row_bytes];
    for (std::size_t k = 0; k < count_[r]; ++k) --freq_[list[k]];
    count_[r] = tokenize(data + r * row_bytes, row_bytes, list, freq_.data());
  }
  const Tokens tokens{tokens_.data(), count_.data(), row_bytes, rows, freq_.data()};
  const BlockCodes codes = block_codes(tokens);
  const std::size_t block_bytes = static_cast<std::size_t>((block_bits(codes, tokens) + 7) / 8);
  constexpr std::size_t kSlack = 8;  // the bit writer stores 8 bytes at a time
  const std::size_t start = out.size(), stream = 2 + block_bytes + 4;
  // Room for a few bytes the caller appends next (a PNG chunk's CRC, the IEND chunk) without moving it.
  out.reserve(start + stream + 64);
  out.resize(start + stream + kSlack);
  out[start] = 0x78, out[start + 1] = 0x01;  // zlib header: deflate, 32 KiB window, no dictionary, "fastest"
  BitWriter writer(&out[start + 2]);
  write_block(codes, tokens, writer);
  std::uint8_t* end = writer.flush();
  const std::uint32_t adler = libdeflate_adler32(1, data, row_bytes * rows);
  for (int s = 24; s >= 0; s -= 8) *end++ = static_cast<std::uint8_t>(adler >> s);
  out.resize(static_cast<std::size_t>(end - out.data()));
}

std::vector<std::uint8_t> zlib_compress_runs(const std::uint8_t* data, std::size_t size) {
  std::vector<std::uint8_t> out;
  RunDeflater().append_zlib(data, size, size ? 1 : 0, {}, out);
  return out;
}

}  // namespace qs::media
