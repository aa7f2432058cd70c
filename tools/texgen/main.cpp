// texgen OUTDIR: writes the procedural scene textures (bricks.png, stone.png, tile.png) into OUTDIR.
// The build's regen_textures target runs it on assets/textures.
#include <cstdio>
#include <exception>
#include <filesystem>

#include "textures.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: texgen OUTDIR\n");
    return 2;
  }
  try {
    const std::filesystem::path dir = argv[1];
    std::filesystem::create_directories(dir);
    for (const qs::texgen::Texture& t : qs::texgen::all_textures()) {
      qs::assets::save_png(dir / t.file, t.make());
      std::printf("texgen: wrote %s\n", (dir / t.file).string().c_str());
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "texgen: %s\n", e.what());
    return 1;
  }
  return 0;
}
