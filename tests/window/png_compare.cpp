// qs_window_compare EXPECTED.png ACTUAL.png: the golden tolerance (tests/golden/compare.h: per-channel
// |delta| <= 2/255, at most 0.1% of pixels off by more than 1). Exit 0 when it passes, 1 when not, 2 for
// unreadable files. Used by the window tests to compare a window screenshot with the headless render.
#include <cstdio>
#include <exception>

#include "assets/image.h"
#include "compare.h"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: %s EXPECTED.png ACTUAL.png\n", argv[0]);
    return 2;
  }
  try {
    const qs::assets::Image expected = qs::assets::load_png(argv[1]);
    const qs::assets::Image actual = qs::assets::load_png(argv[2]);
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
