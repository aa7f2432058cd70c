// Writes PNGs on a worker thread (media/frame_worker.h) so a capture's render loop does not wait for
// the encoder; PngFilesSink is the same as a capture's FrameSink, one file per frame. At most kPngQueueDepth
// images wait: push() blocks while the queue is full, so memory stays bounded (besides them: two written
// images' buffers kept for reuse, and the encoder's PngScratch).
#pragma once

#include <deque>
#include <filesystem>
#include <mutex>
#include <vector>

#include "assets/image.h"
#include "media/frame_sink.h"
#include "media/frame_worker.h"
#include "media/png_encode.h"

namespace qs::media {

class PngWriter {
 public:
  PngWriter();
  ~PngWriter();  // finishes the queue; errors are dropped here (call finish() to see them)
  PngWriter(const PngWriter&) = delete;
  PngWriter& operator=(const PngWriter&) = delete;

  // Queues one file (written atomically by save_frame_png). Rethrows an earlier write's error.
  void push(std::filesystem::path path, assets::Image image,
            PngEncoding encoding = PngEncoding::kBestFilterLevel6);
  // Waits until every queued file is written; rethrows the first write error.
  void finish();
  // A pixel buffer of an image already written (empty when there is none), to fill and push again: a
  // capture then copies each frame into memory that is already mapped instead of a fresh allocation.
  std::vector<std::uint8_t> spare_pixels();

 private:
  struct File {
    std::filesystem::path path;
    PngEncoding encoding = PngEncoding::kBestFilterLevel6;
  };
  void write(assets::Image& image);  // on the worker: the oldest queued file

  std::mutex mutex_;
  std::deque<File> files_;  // one per queued image, in push order (the worker consumes in that order)
  std::vector<std::vector<std::uint8_t>> spares_;  // written images' pixels, a few (png_writer.cpp)
  PngScratch scratch_;                             // the worker's encoding buffers
  FrameWorker worker_;                             // last: its thread uses files_, so it stops first
};

// A capture's frames as PNG files: frame i is written to paths[i] (a sequence's frame_NNNN.png, or one
// image), atomically, on the writer's thread. push() rethrows an earlier write's error.
class PngFilesSink final : public FrameSink {
 public:
  PngFilesSink(std::vector<std::filesystem::path> paths, PngEncoding encoding)
      : paths_(std::move(paths)), encoding_(encoding) {}
  std::vector<std::uint8_t> spare_pixels() override { return writer_.spare_pixels(); }
  void push(std::size_t index, assets::Image image) override;
  void finish() override { writer_.finish(); }

 private:
  std::vector<std::filesystem::path> paths_;
  PngEncoding encoding_;
  PngWriter writer_;
};

}  // namespace qs::media
