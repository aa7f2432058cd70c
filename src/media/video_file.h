// A video file as a capture's FrameSink: frames are encoded on a worker thread while the device renders
// the next ones, and the finished file is written atomically (base/atomic_file.h), so a failed encode
// leaves no file at the final name and no temporary behind.
#pragma once

#include <cstddef>
#include <filesystem>

#include "media/frame_sink.h"
#include "media/frame_worker.h"
#include "media/video_encode.h"

namespace qs::media {

class VideoFileSink final : public FrameSink {
 public:
  // Throws std::runtime_error (naming `path`) when the encoder cannot be opened.
  VideoFileSink(std::filesystem::path path, const VideoSettings& settings);
  void push(std::size_t index, assets::Image image) override;
  // Encodes what is left, then writes the file; throws naming the file on any failure.
  void finish() override;
  std::size_t bytes_written() const { return bytes_; }

 private:
  std::filesystem::path path_;
  VideoEncoder encoder_;
  std::size_t next_ = 0;  // the index the encoder expects next
  std::size_t bytes_ = 0;
  FrameWorker worker_;  // last: its thread uses the encoder, so it stops first
};

}  // namespace qs::media
