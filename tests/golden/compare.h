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
};

struct Comparison {
  bool same_size = false;
  bool exact = false;  // identical RGBA bytes (equal hashes)
  bool pass = false;
  std::array<int, 4> max_delta{};  // per channel
  std::uint64_t pixels = 0;
  std::uint64_t pixels_over_one = 0;  // pixels with some channel differing by more than 1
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
