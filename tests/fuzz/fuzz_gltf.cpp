// The glTF loader on .gltf text, tinygltf included. URIs resolve against a folder that does not exist,
// so no input makes it read a file; data: URIs are decoded as usual.
#include <cstddef>
#include <cstdint>

#include "assets/gltf_loader.h"
#include "fuzz_mesh.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    qs::fuzz::check_mesh(
        qs::assets::parse_gltf(qs::fuzz::bytes(data, size), "fuzz.gltf", "/nonexistent/qs-fuzz"));
  } catch (const qs::assets::LoadError&) {
  }
  return 0;
}
