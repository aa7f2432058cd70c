#include "render/png_encode.h"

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
#include "render/run_deflate.h"

namespace qs::render {
namespace {

// PNG row filter types (PNG specification, section 9.2).
enum Filter : std::uint8_t { kNone = 0, kSub = 1, kUp = 2, kAverage = 3, kPaeth = 4 };
constexpr int kFilterCount = 5;

// Single images: libdeflate level 6 with a filter per row, where size matters more than a few
// milliseconds. Sequences use PAETH and run-only deflate (render/run_deflate.h) instead: on the skull's
// frames that costs less than half the CPU of libdeflate level 1 with SUB, files 4-5 % larger, and
// encoding has to keep up with the render loop (bench cases `encode` and `capture`).
constexpr int kSmallLevel = 6;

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

bool opaque(const assets::Image& image) {
  for (std::size_t i = 3; i < image.rgba.size(); i += 4)
    if (image.rgba[i] != 255) return false;
  return true;
}

// The zlib stream's input: per row a filter byte and the filtered pixels (RGB or RGBA).
std::vector<std::uint8_t> filtered_rows(const assets::Image& image, std::size_t bpp,
                                        assets::PngEffort effort) {
  const std::size_t n = std::size_t(image.width) * bpp;
  std::vector<std::uint8_t> out((n + 1) * image.height);
  std::vector<std::uint8_t> cur(n), prev(n, 0), scratch;
  for (std::uint32_t y = 0; y < image.height; ++y) {
    const std::uint8_t* src = &image.rgba[std::size_t(y) * image.width * 4];
    if (bpp == 4) {
      std::memcpy(cur.data(), src, n);
    } else {
      for (std::size_t x = 0; x < image.width; ++x) std::memcpy(&cur[x * 3], &src[x * 4], 3);
    }
    const Filter f =
        effort == assets::PngEffort::Fast ? kPaeth : best_filter(cur.data(), prev.data(), n, bpp, scratch);
    std::uint8_t* dst = &out[y * (n + 1)];
    dst[0] = f;
    filter_row(f, cur.data(), prev.data(), n, bpp, dst + 1);
    cur.swap(prev);
  }
  return out;
}

void put_u32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  for (int s = 24; s >= 0; s -= 8) out.push_back(static_cast<std::uint8_t>(v >> s));
}

void put_chunk(std::vector<std::uint8_t>& out, const char type[4], const std::uint8_t* data,
               std::size_t size) {
  put_u32(out, static_cast<std::uint32_t>(size));
  const std::size_t start = out.size();
  out.insert(out.end(), type, type + 4);
  if (size) out.insert(out.end(), data, data + size);
  put_u32(out, static_cast<std::uint32_t>(libdeflate_crc32(0, &out[start], size + 4)));
}

struct CompressorDeleter {
  void operator()(libdeflate_compressor* c) const { libdeflate_free_compressor(c); }
};

std::vector<std::uint8_t> zlib_compress(const std::vector<std::uint8_t>& in, int level) {
  const std::unique_ptr<libdeflate_compressor, CompressorDeleter> c(libdeflate_alloc_compressor(level));
  if (!c) throw std::runtime_error("encode_frame_png: out of memory");
  std::vector<std::uint8_t> out(libdeflate_zlib_compress_bound(c.get(), in.size()));
  const std::size_t size = libdeflate_zlib_compress(c.get(), in.data(), in.size(), out.data(), out.size());
  if (size == 0) throw std::runtime_error("encode_frame_png: compression failed");
  out.resize(size);
  return out;
}

}  // namespace

std::vector<std::uint8_t> encode_frame_png(const assets::Image& image, assets::PngEffort effort) {
  if (image.width == 0 || image.height == 0 ||
      image.rgba.size() != std::size_t(image.width) * image.height * 4)
    throw std::invalid_argument("encode_frame_png: pixel buffer does not match width x height x 4");
  const bool rgb = opaque(image);
  const std::vector<std::uint8_t> rows = filtered_rows(image, rgb ? 3 : 4, effort);
  const std::vector<std::uint8_t> idat = effort == assets::PngEffort::Fast
                                             ? zlib_compress_runs(rows.data(), rows.size())
                                             : zlib_compress(rows, kSmallLevel);
  if (idat.size() > 0x7fffffffu)
    throw std::runtime_error("encode_frame_png: image too large for one PNG chunk");
  std::vector<std::uint8_t> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  std::vector<std::uint8_t> ihdr;
  put_u32(ihdr, image.width);
  put_u32(ihdr, image.height);
  // Bit depth 8; colour type 2 (RGB) or 6 (RGBA); deflate; adaptive filtering; no interlace.
  ihdr.insert(ihdr.end(), {8, static_cast<std::uint8_t>(rgb ? 2 : 6), 0, 0, 0});
  put_chunk(png, "IHDR", ihdr.data(), ihdr.size());
  put_chunk(png, "IDAT", idat.data(), idat.size());
  put_chunk(png, "IEND", nullptr, 0);
  return png;
}

void save_frame_png(const std::filesystem::path& path, const assets::Image& image, assets::PngEffort effort) {
  std::vector<std::uint8_t> png;
  try {
    png = encode_frame_png(image, effort);
  } catch (const std::exception& e) {
    throw std::runtime_error(path.string() + ": " + e.what());
  }
  base::write_file_atomically(path, std::string_view(reinterpret_cast<const char*>(png.data()), png.size()),
                              base::Sync::Fast);
}

}  // namespace qs::render
