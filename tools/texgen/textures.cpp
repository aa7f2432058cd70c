#include "textures.h"

namespace qs::texgen {

const std::vector<Texture>& all_textures() {
  static const std::vector<Texture> list = {
      {"bricks.png", &make_bricks}, {"stone.png", &make_stone}, {"tile.png", &make_tile}};
  return list;
}

}  // namespace qs::texgen
