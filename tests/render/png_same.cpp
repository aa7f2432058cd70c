// qs_png_same A.png B.png [C.png D.png ...]: exit 0 when every pair decodes to the same size and the
// same RGBA bytes, 1 when a pair differs (with the count of differing pixels), 2 for an unreadable file.
// The CLI tests use it to show that --no-static-cache and the cache write identical pictures.
#include <cstdio>
#include <cstring>
#include <exception>

#include "assets/image.h"

int main(int argc, char** argv) {
  if (argc < 3 || argc % 2 == 0) {
    std::fprintf(stderr, "usage: %s A.png B.png [C.png D.png ...]\n", argv[0]);
    return 2;
  }
  int rc = 0;
  for (int i = 1; i + 1 < argc; i += 2) {
    try {
      const qs::assets::Image a = qs::assets::load_png(argv[i]), b = qs::assets::load_png(argv[i + 1]);
      std::size_t differ = 0;
      const bool same_size = a.width == b.width && a.height == b.height;
      if (same_size)
        for (std::size_t p = 0; p < a.rgba.size(); p += 4)
          differ += std::memcmp(&a.rgba[p], &b.rgba[p], 4) != 0;
      std::printf("%s vs %s: %ux%u vs %ux%u, %zu pixels differ\n", argv[i], argv[i + 1], a.width, a.height,
                  b.width, b.height, differ);
      if (!same_size || differ || a.rgba.empty()) rc = rc == 2 ? 2 : 1;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "%s\n", e.what());
      rc = 2;
    }
  }
  return rc;
}
