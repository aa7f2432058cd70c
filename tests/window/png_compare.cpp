// qs_window_compare EXPECTED.png ACTUAL.png [X,Y,W,H]: the golden tolerance (tests/golden/compare.h:
// per-channel |delta| <= 2/255, at most 0.1% of pixels off by more than 1). Exit 0 when it passes, 1 when
// not, 2 for unreadable files. Used by the window tests to compare a window screenshot with the headless
// render; with X,Y,W,H only that rectangle of ACTUAL is compared (compare mode's grid beside the lab's
// column).
#include <algorithm>
#include <cstdio>
#include <exception>
#include <stdexcept>
#include <string>
#include <vector>

#include "assets/image.h"
#include "compare.h"

namespace {
// The rectangle "X,Y,W,H" of `image` (it must lie inside).
qs::assets::Image crop(const qs::assets::Image& image, const char* rect) {
  unsigned x = 0, y = 0, w = 0, h = 0;
  if (std::sscanf(rect, "%u,%u,%u,%u", &x, &y, &w, &h) != 4 || w == 0 || h == 0 || x + w > image.width ||
      y + h > image.height)
    throw std::runtime_error(std::string("bad crop rectangle '") + rect + "' for the image");
  qs::assets::Image out{w, h, std::vector<std::uint8_t>(std::size_t(w) * h * 4)};
  for (unsigned r = 0; r < h; ++r)
    std::copy_n(image.rgba.begin() + (std::ptrdiff_t(y + r) * image.width + x) * 4, std::size_t(w) * 4,
                out.rgba.begin() + std::ptrdiff_t(r) * w * 4);
  return out;
}
}  // namespace

int main(int argc, char** argv) {
  if (argc != 3 && argc != 4) {
    std::fprintf(stderr, "usage: %s EXPECTED.png ACTUAL.png [X,Y,W,H]\n", argv[0]);
    return 2;
  }
  try {
    const qs::assets::Image expected = qs::assets::load_png(argv[1]);
    qs::assets::Image actual = qs::assets::load_png(argv[2]);
    if (argc == 4) actual = crop(actual, argv[3]);
    const qs::golden::Comparison c = qs::golden::compare(expected, actual);
    std::printf(
        "compare: %ux%u vs %ux%u, exact %s, max delta r%d g%d b%d a%d, %llu of %llu pixels off by more "
        "than 1: %s\n",
        expected.width, expected.height, actual.width, actual.height, c.exact ? "yes" : "no", c.max_delta[0],
        c.max_delta[1], c.max_delta[2], c.max_delta[3], static_cast<unsigned long long>(c.pixels_over_one),
        static_cast<unsigned long long>(c.pixels), c.pass ? "PASS" : "FAIL");
    return c.pass ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "compare: %s\n", e.what());
    return 2;
  }
}
