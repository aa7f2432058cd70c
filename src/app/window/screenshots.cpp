#include "app/window/screenshots.h"

#include <cstdio>
#include <utility>

#include "render/compare_grid.h"

namespace qs::app {

namespace {

// The capture path of `quatskull render`: the readback's RGBA rows (opaque as rendered), written as
// PNG (atomically) by the PNG worker thread.
void write_png(media::PngWriter& writer, const std::string& path, const std::uint8_t* rgba, VkExtent2D e,
               std::string* status) {
  assets::Image img{e.width, e.height,
                    std::vector<std::uint8_t>(rgba, rgba + std::size_t(e.width) * e.height * 4)};
  writer.push(path, std::move(img));
  std::fprintf(stderr, "window: screenshot %s (%ux%u)\n", path.c_str(), e.width, e.height);
  if (status) *status = "saved " + path;
}

}  // namespace

render::WindowTarget::Capture screenshot_capture(const CaptureRequest& request,
                                                 std::vector<render::CellLabel> labels,
                                                 const render::CellRect& grid_area, media::PngWriter& png,
                                                 WindowReport& report, std::string* status) {
  if (request.overlay) labels.clear();
  return [&png, &report, status, path = request.path, overlay = request.overlay, labels = std::move(labels),
          area = grid_area](const std::uint8_t* rgba, VkExtent2D e) {
    // The renderer's grid: in the area when it lies inside the image, else the whole image (renderer.cpp).
    const bool inside = area.width > 0 && area.x + area.width <= e.width && area.y + area.height <= e.height;
    const render::CellRect where = inside ? area : render::CellRect{0, 0, e.width, e.height};
    const render::GridLayout grid =
        labels.empty() ? render::GridLayout{} : render::grid_layout(where, labels.size());
    if (grid.cells.empty()) {
      write_png(png, path, rgba, e, status);
    } else {
      std::vector<std::uint8_t> copy(rgba, rgba + std::size_t(e.width) * e.height * 4);
      render::stamp_labels({copy, int(e.width), int(e.height)}, grid, labels);
      write_png(png, path, copy.data(), e, status);
    }
    report.screenshots.push_back({path, {e.width, e.height}, overlay});
  };
}

}  // namespace qs::app
