// Where a capture's frames go: PNG files (media/png_writer.h), a video (media/video_file.h) or a
// contact sheet (media/contact_sheet.h). The renderer's capture loop (render/capture.h) hands every
// read-back frame to one, so render knows no file format and media no GPU.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "assets/image.h"

namespace qs::media {

// push() is called on the capturing thread, once per frame, in frame order (index = the frame's
// position); it should hand the work to another thread so that rendering goes on. finish() is called
// after the last push and completes (and rethrows) the work. When the capture throws, finish() is not
// called: the sink's destructor must drop or complete what it holds without throwing.
class FrameSink {
 public:
  virtual ~FrameSink() = default;
  // A pixel buffer of a frame already consumed, for the caller to fill and push again (empty: none; the
  // caller allocates). Saves a fresh image-sized allocation per frame.
  virtual std::vector<std::uint8_t> spare_pixels() { return {}; }
  virtual void push(std::size_t index, assets::Image image) = 0;
  virtual void finish() = 0;
};

}  // namespace qs::media
