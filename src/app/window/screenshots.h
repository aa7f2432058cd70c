// A CaptureRequest (app/core/capture_controller.h) as the window target's readback callback: the frame's
// RGBA rows, written as PNG (atomically) by the PNG worker thread and recorded in the run report once
// read back. A scene screenshot in compare mode gets the cells' labels stamped as `render --compare`
// does, so the two give the same bytes (the overlay's labels are ImGui's, not in the scene image).
#pragma once

#include <string>
#include <vector>

#include "anim/compare.h"
#include "app/core/capture_controller.h"
#include "app/core/window_report.h"
#include "media/png_writer.h"
#include "render/compare_grid.h"
#include "render/window_target.h"

namespace qs::app {

// `labels`: the compare grid's cells' labels (methods or skinnings), in cell order (empty: one view, nothing
// stamped; ignored for an overlay screenshot), their grid in `grid_area` (FrameInput::grid_area). `status`,
// when given, receives "saved PATH". `png`, `report` and `status` must outlive the capture.
render::WindowTarget::Capture screenshot_capture(const CaptureRequest& request,
                                                 std::vector<render::CellLabel> labels,
                                                 const render::CellRect& grid_area, media::PngWriter& png,
                                                 WindowReport& report, std::string* status);

}  // namespace qs::app
