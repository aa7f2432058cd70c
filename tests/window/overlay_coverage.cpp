// qs_overlay_coverage SCENE.png SHOWN.png [MAX_PERCENT]: the share of pixels that differ in any channel
// between the window's scene-only screenshot and the one with the overlay (panels and motion path),
// i.e. how much of the scene the overlay hides. Exit 1 when above MAX_PERCENT, 2 for bad input.
#include <cstdio>
#include <cstdlib>
#include <exception>

#include "assets/image.h"

int main(int argc, char** argv) {
  if (argc != 3 && argc != 4) {
    std::fprintf(stderr, "usage: %s SCENE.png SHOWN.png [MAX_PERCENT]\n", argv[0]);
    return 2;
  }
  try {
    const qs::assets::Image a = qs::assets::load_png(argv[1]);
    const qs::assets::Image b = qs::assets::load_png(argv[2]);
    if (a.width != b.width || a.height != b.height) {
      std::fprintf(stderr, "coverage: sizes differ: %ux%u vs %ux%u\n", a.width, a.height, b.width, b.height);
      return 2;
    }
    const std::size_t pixels = std::size_t(a.width) * a.height;
    std::size_t differ = 0;
    for (std::size_t i = 0; i < pixels; ++i) {
      const std::uint8_t* p = &a.rgba[i * 4];
      const std::uint8_t* q = &b.rgba[i * 4];
      differ += p[0] != q[0] || p[1] != q[1] || p[2] != q[2];
    }
    const double percent = pixels ? 100.0 * double(differ) / double(pixels) : 0.0;
    std::printf("overlay coverage at %ux%u: %.1f %% (%zu of %zu pixels differ)\n", a.width, a.height, percent,
                differ, pixels);
    return argc == 4 && percent > std::atof(argv[3]) ? 1 : 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "coverage: %s\n", e.what());
    return 2;
  }
}
