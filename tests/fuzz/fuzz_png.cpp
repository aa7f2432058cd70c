// PNG decoding through the project's entry point (libspng itself is Debian's uninstrumented build):
// a clear LoadError or an image whose buffer matches its size.
#include <cstddef>
#include <cstdint>

#include "assets/image.h"
#include "assets/mesh.h"
#include "fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const qs::assets::Image img = qs::assets::decode_png(qs::fuzz::bytes(data, size), "fuzz.png");
    qs::fuzz::require(img.rgba.size() == std::size_t(img.width) * img.height * 4);
  } catch (const qs::assets::LoadError&) {
  }
  return 0;
}
