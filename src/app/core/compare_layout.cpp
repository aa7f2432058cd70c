#include "app/core/compare_layout.h"

#include <algorithm>
#include <cmath>

namespace qs::app {

CompareLayout compare_layout(std::uint32_t width, std::uint32_t height, bool panels_shown) {
  CompareLayout l;
  l.grid = {0, 0, width, height};
  const auto share = static_cast<std::uint32_t>(std::lround(kLabColumnShare * static_cast<float>(width)));
  const std::uint32_t column = std::clamp(share, kLabColumnMin, kLabColumnMax);
  if (!panels_shown || width < column + kMinGridWidth) return l;
  l.grid.width = width - column;
  l.column = {l.grid.width, 0, column, height};
  return l;
}

}  // namespace qs::app
