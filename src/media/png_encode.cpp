#include "media/png_encode.h"

#include <array>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>

#include <libdeflate.h>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "base/atomic_file.h"
#include "media/run_deflate.h"

namespace qs::media {
namespace {

// PNG row filter types (PNG specification, section 9.2).
enum Filter : std::uint8_t { kNone = 0, kSub = 1, kUp = 2, kAverage = 3, kPaeth = 4 };
constexpr int kFilterCount = 5;

// Single images: libdeflate level 6 with a filter per row, where size matters more than a few
// milliseconds. Sequences use PAETH and run-only deflate (media/run_deflate.h) instead: on the skull's
// frames that costs less than half the CPU of libdeflate level 1 with SUB, files 4-5 % larger, and
// encoding has to keep up with the render loop (bench cases `encode` and `capture`; bench/media_bench.cpp).
constexpr int kBestFilterLevel = 6;

std::uint8_t paeth(int a, int b, int c) {
  const int p = a + b - c;
  const int pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
  if (pa <= pb && pa <= pc) return static_cast<std::uint8_t>(a);
  return static_cast<std::uint8_t>(pb <= pc ? b : c);
}

template <Filter F>
void filter_row(const std::uint8_t* row, const std::uint8_t* prev, std::size_t n, std::size_t bpp,
                std::uint8_t* out) {
  for (std::size_t i = 0; i < n; ++i) {
    const int a = i >= bpp ? row[i - bpp] : 0, b = prev[i];
    int predicted = 0;
    if constexpr (F == kSub) predicted = a;
    if constexpr (F == kUp) predicted = b;
    if constexpr (F == kAverage) predicted = (a + b) / 2;
    out[i] = static_cast<std::uint8_t>(row[i] - predicted);
  }
}

#if defined(__SSE2__)
// paeth() on eight 16-bit lanes: p - a = b - c, p - b = a - c, p - c = (a - c) + (b - c).
__m128i paeth_lanes(__m128i a, __m128i b, __m128i c) {
  const auto abs16 = [](__m128i v) { return _mm_max_epi16(v, _mm_sub_epi16(_mm_setzero_si128(), v)); };
  const __m128i bc = _mm_sub_epi16(b, c), ac = _mm_sub_epi16(a, c);
  const __m128i pa = abs16(bc), pb = abs16(ac), pc = abs16(_mm_add_epi16(bc, ac));
  const __m128i not_a = _mm_or_si128(_mm_cmpgt_epi16(pa, pb), _mm_cmpgt_epi16(pa, pc));
  const __m128i not_b = _mm_cmpgt_epi16(pb, pc);
  const __m128i b_or_c = _mm_or_si128(_mm_and_si128(not_b, c), _mm_andnot_si128(not_b, b));
  return _mm_or_si128(_mm_and_si128(not_a, b_or_c), _mm_andnot_si128(not_a, a));
}
#endif

// The PAETH filter, 16 bytes at a time where SSE2 is there (every x86-64): when encoding, every
// predictor input is an original byte, so the bytes do not depend on each other. Its predictor is
// paeth()'s (the encode tests decode every file back to the pixels, with widths that use both loops).
void paeth_row(const std::uint8_t* row, const std::uint8_t* prev, std::size_t n, std::size_t bpp,
               std::uint8_t* out) {
  std::size_t i = 0;
  for (; i < bpp && i < n; ++i) out[i] = static_cast<std::uint8_t>(row[i] - prev[i]);  // a = c = 0: b
#if defined(__SSE2__)
  const __m128i zero = _mm_setzero_si128();
  const auto load = [](const std::uint8_t* p) {
    return _mm_loadu_si128(reinterpret_cast<const __m128i*>(p));
  };
  for (; i + 16 <= n; i += 16) {
    const __m128i a = load(row + i - bpp), b = load(prev + i), c = load(prev + i - bpp);
    const __m128i lo =
        paeth_lanes(_mm_unpacklo_epi8(a, zero), _mm_unpacklo_epi8(b, zero), _mm_unpacklo_epi8(c, zero));
    const __m128i hi =
        paeth_lanes(_mm_unpackhi_epi8(a, zero), _mm_unpackhi_epi8(b, zero), _mm_unpackhi_epi8(c, zero));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out + i),
                     _mm_sub_epi8(load(row + i), _mm_packus_epi16(lo, hi)));
  }
#endif
  for (; i < n; ++i) out[i] = static_cast<std::uint8_t>(row[i] - paeth(row[i - bpp], prev[i], prev[i - bpp]));
}

// Filters `n` bytes of `row` (bpp bytes per pixel; `prev` is the row above, all zero for the first).
void filter_row(Filter f, const std::uint8_t* row, const std::uint8_t* prev, std::size_t n, std::size_t bpp,
                std::uint8_t* out) {
  switch (f) {
    case kNone:
      std::memcpy(out, row, n);
      return;
    case kSub:
      return filter_row<kSub>(row, prev, n, bpp, out);
    case kUp:
      return filter_row<kUp>(row, prev, n, bpp, out);
    case kAverage:
      return filter_row<kAverage>(row, prev, n, bpp, out);
    case kPaeth:
      return paeth_row(row, prev, n, bpp, out);
  }
}

// libpng's heuristic: the filter whose output, read as signed bytes, has the smallest absolute sum.
Filter best_filter(const std::uint8_t* row, const std::uint8_t* prev, std::size_t n, std::size_t bpp,
                   std::vector<std::uint8_t>& scratch) {
  scratch.resize(n);
  Filter best = kNone;
  std::uint64_t best_sum = UINT64_MAX;
  for (int f = 0; f < kFilterCount; ++f) {
    filter_row(static_cast<Filter>(f), row, prev, n, bpp, scratch.data());
    std::uint64_t sum = 0;
    for (std::size_t i = 0; i < n; ++i) sum += static_cast<std::uint64_t>(std::abs(std::int8_t(scratch[i])));
    if (sum < best_sum) best_sum = sum, best = static_cast<Filter>(f);
  }
  return best;
}

// Every alpha byte 255: the AND of all of them, eight bytes at a time (the compiler vectorises it).
bool opaque(const assets::Image& image) {
  const std::uint8_t* p = image.rgba.data();
  const std::size_t n = image.rgba.size();
  std::array<std::uint8_t, 8> acc;
  acc.fill(255);
  std::size_t i = 0;
  for (; i + 8 <= n; i += 8)
    for (std::size_t j = 0; j < 8; ++j) acc[j] &= p[i + j];
  for (; i < n; i += 4) acc[3] &= p[i + 3];  // an odd pixel count leaves one pixel
  return (acc[3] & acc[7]) == 255;
}

// One row of RGBA as RGB. Each pixel is copied as four bytes, the fourth overwritten by the next pixel:
// `dst` needs one byte of room past 3 * width.
void rgb_row(const std::uint8_t* src, std::size_t width, std::uint8_t* dst) {
  for (std::size_t x = 0; x < width; ++x) std::memcpy(dst + 3 * x, src + 4 * x, 4);
}

// Converts source row y into `dst` (RGB or RGBA copy).
void source_row(const assets::Image& image, std::uint32_t y, std::size_t bpp, std::uint8_t* dst) {
  const std::uint8_t* src = &image.rgba[std::size_t(y) * image.width * 4];
  if (bpp == 4)
    std::memcpy(dst, src, std::size_t(image.width) * 4);
  else
    rgb_row(src, image.width, dst);
}

// Which filtered rows differ from the last kPaethRuns frame's, in s.changed: row y's PAETH bytes depend on
// source rows y and y - 1 only. Every row when the last frame had another shape (or there was none).
void find_changed_rows(const assets::Image& image, std::size_t bpp, PngScratch& s) {
  const bool same = s.last_bpp == bpp && s.last_width == image.width && s.last_height == image.height;
  s.changed.assign(image.height, 1);
  if (!same) return;
  const std::size_t stride = std::size_t(image.width) * 4;
  bool above = false;  // source row y - 1 changed
  for (std::uint32_t y = 0; y < image.height; ++y) {
    const bool row = std::memcmp(&image.rgba[y * stride], &s.last[y * stride], stride) != 0;
    s.changed[y] = row || above;
    above = row;
  }
}

// The zlib stream's input: per row a filter byte and the filtered pixels (RGB or RGBA), in s.rows. kPaethRuns
// refilters only the rows find_changed_rows marks (the others hold the last frame's bytes).
void filter_rows(const assets::Image& image, std::size_t bpp, PngEncoding encoding, PngScratch& s) {
  const std::size_t n = std::size_t(image.width) * bpp;
  const bool fast = encoding == PngEncoding::kPaethRuns;
  if (fast)
    find_changed_rows(image, bpp, s);
  else
    s.changed.assign(image.height, 1);
  s.rows.resize((n + 1) * image.height);
  s.cur.resize(n + 1);  // rgb_row's byte of room
  s.prev.resize(n + 1);
  bool prev_is_above = false;  // s.prev holds source row y - 1 (the last row filtered was y - 1)
  for (std::uint32_t y = 0; y < image.height; ++y) {
    if (!s.changed[y]) {
      prev_is_above = false;
      continue;
    }
    if (y == 0)
      std::fill(s.prev.begin(), s.prev.end(), std::uint8_t{0});
    else if (!prev_is_above)
      source_row(image, y - 1, bpp, s.prev.data());
    source_row(image, y, bpp, s.cur.data());
    const Filter f = fast ? kPaeth : best_filter(s.cur.data(), s.prev.data(), n, bpp, s.filter);
    std::uint8_t* dst = &s.rows[y * (n + 1)];
    dst[0] = f;
    filter_row(f, s.cur.data(), s.prev.data(), n, bpp, dst + 1);
    s.cur.swap(s.prev);
    prev_is_above = true;
  }
  if (fast && s.remember) {
    s.last.assign(image.rgba.begin(), image.rgba.end());
    s.last_width = image.width, s.last_height = image.height, s.last_bpp = bpp;
  } else {
    s.last_bpp = 0;  // the rows are another filter's: the next kPaethRuns frame starts afresh
  }
}

void put_u32_at(std::uint8_t* p, std::uint32_t v) {  // big-endian, as PNG stores integers
  for (int s = 24; s >= 0; s -= 8) *p++ = static_cast<std::uint8_t>(v >> s);
}

void put_u32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  out.resize(out.size() + 4);
  put_u32_at(&out[out.size() - 4], v);
}

// Starts a chunk: its length, patched by end_chunk, and its type.
std::size_t begin_chunk(std::vector<std::uint8_t>& out, const char type[4]) {
  put_u32(out, 0);
  out.insert(out.end(), type, type + 4);
  return out.size() - 8;
}

// Patches the length of the chunk begun at `start` and appends its CRC (over type and data).
void end_chunk(std::vector<std::uint8_t>& out, std::size_t start) {
  const std::size_t size = out.size() - start - 8;
  if (size > 0x7fffffffu) throw std::runtime_error("encode_frame_png: image too large for one PNG chunk");
  put_u32_at(&out[start], static_cast<std::uint32_t>(size));
  put_u32(out, static_cast<std::uint32_t>(libdeflate_crc32(0, &out[start + 4], size + 4)));
}

struct CompressorDeleter {
  void operator()(libdeflate_compressor* c) const { libdeflate_free_compressor(c); }
};

// libdeflate's zlib stream of `in`, appended to `out`.
void append_zlib(const std::vector<std::uint8_t>& in, int level, std::vector<std::uint8_t>& out) {
  const std::unique_ptr<libdeflate_compressor, CompressorDeleter> c(libdeflate_alloc_compressor(level));
  if (!c) throw std::runtime_error("encode_frame_png: out of memory");
  const std::size_t start = out.size();
  out.resize(start + libdeflate_zlib_compress_bound(c.get(), in.size()));
  const std::size_t size =
      libdeflate_zlib_compress(c.get(), in.data(), in.size(), &out[start], out.size() - start);
  if (size == 0) throw std::runtime_error("encode_frame_png: compression failed");
  out.resize(start + size);
}

}  // namespace

const std::vector<std::uint8_t>& encode_frame_png(const assets::Image& image, PngEncoding encoding,
                                                  PngScratch& scratch) {
  if (image.width == 0 || image.height == 0 ||
      image.rgba.size() != std::size_t(image.width) * image.height * 4)
    throw std::invalid_argument("encode_frame_png: pixel buffer does not match width x height x 4");
  const bool rgb = opaque(image);
  filter_rows(image, rgb ? 3 : 4, encoding, scratch);
  std::vector<std::uint8_t>& png = scratch.png;
  png.assign({0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'});
  std::size_t chunk = begin_chunk(png, "IHDR");
  put_u32(png, image.width);
  put_u32(png, image.height);
  // Bit depth 8; colour type 2 (RGB) or 6 (RGBA); deflate; adaptive filtering; no interlace.
  png.insert(png.end(), {8, static_cast<std::uint8_t>(rgb ? 2 : 6), 0, 0, 0});
  end_chunk(png, chunk);
  chunk = begin_chunk(png, "IDAT");
  if (encoding == PngEncoding::kPaethRuns)
    scratch.deflater.append_zlib(scratch.rows.data(), scratch.rows.size() / image.height, image.height,
                                 scratch.changed, png);
  else
    append_zlib(scratch.rows, kBestFilterLevel, png);
  end_chunk(png, chunk);
  end_chunk(png, begin_chunk(png, "IEND"));
  return png;
}

std::vector<std::uint8_t> encode_frame_png(const assets::Image& image, PngEncoding encoding) {
  PngScratch scratch;
  scratch.remember = false;  // one frame: no next one to compare with
  encode_frame_png(image, encoding, scratch);
  return std::move(scratch.png);
}

void save_frame_png(const std::filesystem::path& path, const assets::Image& image, PngEncoding encoding,
                    PngScratch& scratch) {
  const std::vector<std::uint8_t>* png = nullptr;
  try {
    png = &encode_frame_png(image, encoding, scratch);
  } catch (const std::exception& e) {
    throw std::runtime_error(path.string() + ": " + e.what());
  }
  base::write_file_atomically(path, std::string_view(reinterpret_cast<const char*>(png->data()), png->size()),
                              base::Sync::Fast);
}

void save_frame_png(const std::filesystem::path& path, const assets::Image& image, PngEncoding encoding) {
  PngScratch scratch;
  scratch.remember = false;
  save_frame_png(path, image, encoding, scratch);
}

}  // namespace qs::media
