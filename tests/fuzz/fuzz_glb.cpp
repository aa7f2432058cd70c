// The glTF loader on .glb containers, tinygltf included. The header's total-length field is set to the
// input's size first, so mutations spend their time on the chunks rather than on that one check.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>

#include "assets/gltf_loader.h"
#include "fuzz_mesh.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string glb(qs::fuzz::bytes(data, size));
  if (glb.size() >= 12 && glb.compare(0, 4, "glTF") == 0) {
    const std::uint32_t length = static_cast<std::uint32_t>(glb.size());
    std::memcpy(glb.data() + 8, &length, 4);
  }
  try {
    qs::fuzz::check_mesh(qs::assets::parse_gltf(glb, "fuzz.glb", "/nonexistent/qs-fuzz"));
  } catch (const qs::assets::LoadError&) {
  }
  return 0;
}
