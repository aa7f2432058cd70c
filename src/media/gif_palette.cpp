// Median-cut palette and Floyd–Steinberg dithering (see gif_palette.h).
#include "media/gif_palette.h"

#include <algorithm>
#include <climits>
#include <stdexcept>

namespace qs::media {

namespace {

constexpr int kMask = (1 << ColourHistogram::kBits) - 1;

int bin_channel(std::uint32_t bin, int ch) {
  return static_cast<int>(bin >> (ColourHistogram::kBits * (2 - ch))) & kMask;
}

// A box of histogram bins: bins[begin, end) of the shared list, with its pixel count and extent.
struct Box {
  std::size_t begin = 0, end = 0;
  std::uint64_t count = 0;
  int lo[3] = {kMask, kMask, kMask}, hi[3] = {0, 0, 0};

  int widest() const {
    int best = 0;
    for (int ch = 1; ch < 3; ++ch)
      if (hi[ch] - lo[ch] > hi[best] - lo[best]) best = ch;
    return best;
  }
  std::uint64_t priority() const { return count * std::uint64_t(hi[widest()] - lo[widest()]); }
};

Box make_box(const std::vector<std::uint32_t>& bins, std::size_t begin, std::size_t end,
             const ColourHistogram& h) {
  Box b;
  b.begin = begin;
  b.end = end;
  for (std::size_t i = begin; i < end; ++i) {
    b.count += h.bins()[bins[i]].count;
    for (int ch = 0; ch < 3; ++ch) {
      b.lo[ch] = std::min(b.lo[ch], bin_channel(bins[i], ch));
      b.hi[ch] = std::max(b.hi[ch], bin_channel(bins[i], ch));
    }
  }
  return b;
}

// Splits `box` at the pixel median of its widest channel; both halves keep at least one bin.
std::pair<Box, Box> split(std::vector<std::uint32_t>& bins, const Box& box, const ColourHistogram& h) {
  const int ch = box.widest();
  std::sort(bins.begin() + std::ptrdiff_t(box.begin), bins.begin() + std::ptrdiff_t(box.end),
            [ch](std::uint32_t a, std::uint32_t b) {
              const int ca = bin_channel(a, ch), cb = bin_channel(b, ch);
              return ca != cb ? ca < cb : a < b;
            });
  std::uint64_t acc = 0;
  std::size_t cut = box.begin + 1;
  for (std::size_t i = box.begin; i + 1 < box.end; ++i) {
    acc += h.bins()[bins[i]].count;
    cut = i + 1;
    if (2 * acc >= box.count) break;
  }
  return {make_box(bins, box.begin, cut, h), make_box(bins, cut, box.end, h)};
}

Rgb box_mean(const std::vector<std::uint32_t>& bins, const Box& box, const ColourHistogram& h) {
  std::uint64_t sum[3] = {0, 0, 0};
  for (std::size_t i = box.begin; i < box.end; ++i)
    for (int ch = 0; ch < 3; ++ch) sum[ch] += h.bins()[bins[i]].sum[ch];
  Rgb c;
  for (int ch = 0; ch < 3; ++ch) c[ch] = static_cast<std::uint8_t>((sum[ch] + box.count / 2) / box.count);
  return c;
}

// e / 16 rounded half away from zero, so positive and negative errors are treated alike.
int div16(int e) {
  return e >= 0 ? (e + 8) / 16 : -((8 - e) / 16);
}

}  // namespace

ColourHistogram::ColourHistogram() : bins_(kBins) {}

void ColourHistogram::add(std::span<const std::uint8_t> rgb) {
  for (std::size_t i = 0; i + 2 < rgb.size(); i += 3) {
    const std::uint32_t key = std::uint32_t(rgb[i] >> (8 - kBits)) << (2 * kBits) |
                              std::uint32_t(rgb[i + 1] >> (8 - kBits)) << kBits |
                              std::uint32_t(rgb[i + 2] >> (8 - kBits));
    Bin& b = bins_[key];
    ++b.count;
    for (int ch = 0; ch < 3; ++ch) b.sum[ch] += rgb[i + std::size_t(ch)];
  }
}

std::vector<Rgb> median_cut_palette(const ColourHistogram& histogram, int max_colours) {
  if (max_colours < 1 || max_colours > 256) throw std::invalid_argument("median_cut_palette: 1..256 colours");
  std::vector<std::uint32_t> bins;
  for (std::uint32_t i = 0; i < std::uint32_t(ColourHistogram::kBins); ++i)
    if (histogram.bins()[i].count) bins.push_back(i);
  if (bins.empty()) return {Rgb{0, 0, 0}};
  std::vector<Box> boxes{make_box(bins, 0, bins.size(), histogram)};
  while (int(boxes.size()) < max_colours) {
    // The first box of the highest priority: ties resolve by position, so the result is deterministic.
    auto it = std::max_element(boxes.begin(), boxes.end(),
                               [](const Box& a, const Box& b) { return a.priority() < b.priority(); });
    if (it->priority() == 0) break;  // every box is a single bin (or holds one colour)
    auto [a, b] = split(bins, *it, histogram);
    *it = a;
    boxes.push_back(b);
  }
  std::vector<Rgb> palette;
  palette.reserve(boxes.size());
  for (const Box& b : boxes) palette.push_back(box_mean(bins, b, histogram));
  return palette;
}

PaletteDitherer::PaletteDitherer(std::vector<Rgb> palette)
    : palette_(std::move(palette)), cache_(1 << 18, std::int16_t(-1)) {
  if (palette_.empty() || palette_.size() > 256)
    throw std::invalid_argument("PaletteDitherer: 1..256 colours");
}

std::uint8_t PaletteDitherer::nearest(int r, int g, int b) {
  const int key = (r >> 2) << 12 | (g >> 2) << 6 | (b >> 2);
  if (cache_[std::size_t(key)] >= 0) return static_cast<std::uint8_t>(cache_[std::size_t(key)]);
  // The cell's centre stands for every colour in it.
  const int c[3] = {(r & ~3) + 2, (g & ~3) + 2, (b & ~3) + 2};
  int best = 0, best_d = INT_MAX;
  for (std::size_t i = 0; i < palette_.size(); ++i) {
    int d = 0;
    for (int ch = 0; ch < 3; ++ch)
      d += (c[ch] - palette_[i][std::size_t(ch)]) * (c[ch] - palette_[i][std::size_t(ch)]);
    if (d < best_d) best_d = d, best = int(i);
  }
  cache_[std::size_t(key)] = static_cast<std::int16_t>(best);
  return static_cast<std::uint8_t>(best);
}

std::vector<std::uint8_t> PaletteDitherer::dither(std::span<const std::uint8_t> rgb, int width, int height) {
  if (width <= 0 || height <= 0 || rgb.size() != std::size_t(width) * std::size_t(height) * 3)
    throw std::invalid_argument("PaletteDitherer::dither: size does not match the pixels");
  std::vector<std::uint8_t> out(std::size_t(width) * std::size_t(height));
  // Errors in 1/16 units for this row and the next, one pixel of padding either side.
  const std::size_t w = std::size_t(width);
  std::vector<int> cur((w + 2) * 3, 0), next((w + 2) * 3, 0);
  for (std::size_t y = 0; y < std::size_t(height); ++y) {
    std::fill(next.begin(), next.end(), 0);
    for (std::size_t x = 0; x < w; ++x) {
      const std::uint8_t* p = &rgb[(y * w + x) * 3];
      int v[3];
      for (std::size_t ch = 0; ch < 3; ++ch)
        v[ch] = std::clamp(int(p[ch]) + div16(cur[(x + 1) * 3 + ch]), 0, 255);
      const std::uint8_t idx = nearest(v[0], v[1], v[2]);
      out[y * w + x] = idx;
      for (std::size_t ch = 0; ch < 3; ++ch) {
        const int e = v[ch] - palette_[idx][ch];
        cur[(x + 2) * 3 + ch] += 7 * e;
        next[x * 3 + ch] += 3 * e;
        next[(x + 1) * 3 + ch] += 5 * e;
        next[(x + 2) * 3 + ch] += e;
      }
    }
    std::swap(cur, next);
  }
  return out;
}

}  // namespace qs::media
