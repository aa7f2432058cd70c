// Golden-image comparison (no Vulkan): exact hash, else a small per-channel tolerance with a budget of
// pixels that may differ by more than 1 LSB (lavapipe can move single pixels by 1-2 LSB across CPU ISAs).
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "assets/image.h"

namespace qs::golden {

struct Tolerance {
  int max_channel_delta = 2;             // |actual - expected| <= this for every channel of every pixel
  double max_fraction_over_one = 0.001;  // at most 0.1% of pixels may differ by more than 1 in any channel
  // Only for another driver than the goldens' (qs_golden run --against): at most this fraction of
  // pixels may differ by more than 16 in some channel, and the mean |delta| over all channels stays
  // under max_mean_delta; max_channel_delta and max_fraction_over_one are then not checked. Edges move
  // by a pixel under other rasterisers and anisotropic filtering differs between implementations.
  bool cross_driver = false;
  double max_fraction_over_16 = 0.02;
  double max_mean_delta = 2.0;
};
// The documented tolerance for a GPU driver's render of a golden case against lavapipe's golden.
inline constexpr Tolerance kCrossDriverTolerance{.cross_driver = true};

struct Comparison {
  bool same_size = false;
  bool exact = false;  // identical RGBA bytes (equal hashes)
  bool pass = false;
  std::array<int, 4> max_delta{};  // per channel
  std::uint64_t pixels = 0;
  std::uint64_t pixels_over_one = 0;  // pixels with some channel differing by more than 1
  std::uint64_t pixels_over_16 = 0;   // ... by more than 16
  double mean_delta = 0;              // mean |delta| over every channel of every pixel
  std::uint64_t expected_hash = 0, actual_hash = 0;
};

// FNV-1a 64 of width, height and the RGBA bytes.
std::uint64_t image_hash(const assets::Image& img);
std::string hex(std::uint64_t v);

Comparison compare(const assets::Image& expected, const assets::Image& actual, const Tolerance& tol = {});
// Visual diff: the expected image darkened, pixels that differ painted by how much (1: yellow,
// 2: orange, >2: red). Same size as `expected` (requires same-size inputs).
assets::Image diff_image(const assets::Image& expected, const assets::Image& actual);

}  // namespace qs::golden
