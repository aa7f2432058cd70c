// qs_png_opaque FILE...: exit 0 when every pixel of every file has alpha 255, 1 when one does not
// (with the count and the lowest alpha), 2 for an unreadable file. The window tests use it on
// screenshots that no code forces opaque, to show that the pictures come out of the GPU that way.
#include <algorithm>
#include <cstdio>
#include <exception>

#include "assets/image.h"

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s FILE.png...\n", argv[0]);
    return 2;
  }
  int rc = 0;
  for (int f = 1; f < argc; ++f) {
    try {
      const qs::assets::Image img = qs::assets::load_png(argv[f]);
      std::size_t translucent = 0;
      int lowest = 255;
      for (std::size_t i = 3; i < img.rgba.size(); i += 4) {
        translucent += img.rgba[i] != 255;
        lowest = std::min<int>(lowest, img.rgba[i]);
      }
      std::printf("%s: %ux%u, %zu pixels with alpha < 255 (lowest %d)\n", argv[f], img.width, img.height,
                  translucent, lowest);
      if (translucent || img.rgba.empty()) rc = std::max(rc, 1);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "%s: %s\n", argv[f], e.what());
      rc = 2;
    }
  }
  return rc;
}
