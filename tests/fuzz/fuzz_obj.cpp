// The OBJ loader, tinyobjloader included: a clear LoadError or a mesh that keeps finalize_mesh's
// promises.
#include <cstddef>
#include <cstdint>

#include "assets/obj_loader.h"
#include "fuzz_mesh.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    qs::fuzz::check_mesh(qs::assets::parse_obj(qs::fuzz::bytes(data, size), "fuzz.obj"));
  } catch (const qs::assets::LoadError&) {
  }
  return 0;
}
