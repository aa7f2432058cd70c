// One 8-bit palette for a whole clip (median cut over every frame's colours) and Floyd–Steinberg
// dithering of each frame onto it: what a GIF needs, on the CPU, deterministic (integer arithmetic).
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace qs::media {

// A colour histogram at 5 bits per channel, fed frame by frame (RGB24 pixels, 3 bytes each).
class ColourHistogram {
 public:
  static constexpr int kBits = 5;
  static constexpr int kBins = 1 << (3 * kBits);
  ColourHistogram();
  void add(std::span<const std::uint8_t> rgb);

  struct Bin {
    std::uint64_t count = 0;
    std::uint64_t sum[3] = {0, 0, 0};  // of the exact 8-bit values, so a box's mean is exact
  };
  const std::vector<Bin>& bins() const { return bins_; }

 private:
  std::vector<Bin> bins_;
};

using Rgb = std::array<std::uint8_t, 3>;

// Median cut: splits the histogram's colour box with the most pixels times its widest extent at the
// pixel median of that channel until `max_colours` boxes (or no box can be split); each colour is its
// box's pixel-weighted mean. Contract: 1 <= max_colours <= 256; returns between 1 and max_colours
// colours (one black if the histogram is empty), deterministic for the same histogram.
std::vector<Rgb> median_cut_palette(const ColourHistogram& histogram, int max_colours);

// Maps RGB24 pixels onto `palette` (1..256 colours) with Floyd–Steinberg error diffusion; returns one
// palette index per pixel, rows top to bottom. Nearest colours are looked up through a cache at 6 bits
// per channel that lives as long as the ditherer (one per clip).
class PaletteDitherer {
 public:
  explicit PaletteDitherer(std::vector<Rgb> palette);
  std::vector<std::uint8_t> dither(std::span<const std::uint8_t> rgb, int width, int height);
  const std::vector<Rgb>& palette() const { return palette_; }

 private:
  std::uint8_t nearest(int r, int g, int b);

  std::vector<Rgb> palette_;
  std::vector<std::int16_t> cache_;  // -1: not looked up yet
};

}  // namespace qs::media
