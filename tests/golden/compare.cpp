#include "compare.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>

namespace qs::golden {

std::uint64_t image_hash(const assets::Image& img) {
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&](std::uint8_t b) {
    h ^= b;
    h *= 1099511628211ull;
  };
  for (int s = 0; s < 32; s += 8) mix(std::uint8_t(img.width >> s));
  for (int s = 0; s < 32; s += 8) mix(std::uint8_t(img.height >> s));
  for (std::uint8_t b : img.rgba) mix(b);
  return h;
}

std::string hex(std::uint64_t v) {
  char buf[20];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

Comparison compare(const assets::Image& e, const assets::Image& a, const Tolerance& tol) {
  Comparison c;
  c.expected_hash = image_hash(e);
  c.actual_hash = image_hash(a);
  c.same_size = e.width == a.width && e.height == a.height && e.rgba.size() == a.rgba.size();
  if (!c.same_size) return c;
  c.pixels = std::uint64_t(e.width) * e.height;
  c.exact = c.expected_hash == c.actual_hash && e.rgba == a.rgba;
  std::uint64_t sum = 0;
  for (std::size_t p = 0; p < e.rgba.size(); p += 4) {
    int worst = 0;
    for (int ch = 0; ch < 4; ++ch) {
      const int d = std::abs(int(e.rgba[p + ch]) - int(a.rgba[p + ch]));
      c.max_delta[ch] = std::max(c.max_delta[ch], d);
      worst = std::max(worst, d);
      sum += static_cast<std::uint64_t>(d);
    }
    if (worst > 1) ++c.pixels_over_one;
    if (worst > 16) ++c.pixels_over_16;
  }
  c.mean_delta = c.pixels ? double(sum) / double(4 * c.pixels) : 0.0;
  const int max_all = *std::max_element(c.max_delta.begin(), c.max_delta.end());
  if (tol.cross_driver)
    c.pass = c.exact || (double(c.pixels_over_16) <= tol.max_fraction_over_16 * double(c.pixels) &&
                         c.mean_delta <= tol.max_mean_delta);
  else
    c.pass = c.exact || (max_all <= tol.max_channel_delta &&
                         double(c.pixels_over_one) <= tol.max_fraction_over_one * double(c.pixels));
  return c;
}

assets::Image diff_image(const assets::Image& e, const assets::Image& a) {
  assets::Image d{e.width, e.height, std::vector<std::uint8_t>(e.rgba.size())};
  for (std::size_t p = 0; p + 3 < e.rgba.size() && p + 3 < a.rgba.size(); p += 4) {
    int worst = 0;
    for (int ch = 0; ch < 4; ++ch)
      worst = std::max(worst, std::abs(int(e.rgba[p + ch]) - int(a.rgba[p + ch])));
    const std::uint8_t grey = std::uint8_t((e.rgba[p] + e.rgba[p + 1] + e.rgba[p + 2]) / 12);
    std::uint8_t r = grey, g = grey, b = grey;
    if (worst == 1) r = 255, g = 255, b = 0;
    if (worst == 2) r = 255, g = 140, b = 0;
    if (worst > 2) r = 255, g = 0, b = 0;
    d.rgba[p] = r;
    d.rgba[p + 1] = g;
    d.rgba[p + 2] = b;
    d.rgba[p + 3] = 255;
  }
  return d;
}

}  // namespace qs::golden
