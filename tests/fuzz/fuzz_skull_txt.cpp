// The skull.txt parser (the project's own): a clear LoadError or a sound mesh.
#include <cstddef>
#include <cstdint>

#include "assets/skull_txt.h"
#include "fuzz_mesh.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    qs::fuzz::check_mesh(qs::assets::parse_skull_txt(qs::fuzz::bytes(data, size), "fuzz.txt"));
  } catch (const qs::assets::LoadError&) {
  }
  return 0;
}
