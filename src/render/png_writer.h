// Writes PNGs on a worker thread (render/frame_worker.h) so a capture's render loop does not wait for
// the encoder. At most kPngQueueDepth images wait: push() blocks while the queue is full, so memory
// stays bounded (besides them: two written images' buffers kept for reuse, and the encoder's
// PngScratch).
#pragma once

#include <deque>
#include <filesystem>
#include <mutex>
#include <vector>

#include "assets/image.h"
#include "render/frame_worker.h"
#include "render/png_encode.h"

namespace qs::render {

class PngWriter {
 public:
  PngWriter();
  ~PngWriter();  // finishes the queue; errors are dropped here (call finish() to see them)
  PngWriter(const PngWriter&) = delete;
  PngWriter& operator=(const PngWriter&) = delete;

  // Queues one file (written atomically by save_frame_png). Rethrows an earlier write's error.
  void push(std::filesystem::path path, assets::Image image,
            assets::PngEffort effort = assets::PngEffort::Small);
  // Waits until every queued file is written; rethrows the first write error.
  void finish();
  // A pixel buffer of an image already written (empty when there is none), to fill and push again: a
  // capture then copies each frame into memory that is already mapped instead of a fresh allocation.
  std::vector<std::uint8_t> spare_pixels();

 private:
  struct File {
    std::filesystem::path path;
    assets::PngEffort effort = assets::PngEffort::Small;
  };
  void write(assets::Image& image);  // on the worker: the oldest queued file

  std::mutex mutex_;
  std::deque<File> files_;  // one per queued image, in push order (the worker consumes in that order)
  std::vector<std::vector<std::uint8_t>> spares_;  // written images' pixels, a few (png_writer.cpp)
  PngScratch scratch_;                             // the worker's encoding buffers
  FrameWorker worker_;                             // last: its thread uses files_, so it stops first
};

}  // namespace qs::render
