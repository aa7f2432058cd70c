// Writes PNGs on a worker thread so a capture's render loop does not wait for the encoder. The queue is
// bounded (kPngQueueDepth): push() blocks while it is full, so memory stays bounded.
#pragma once

#include <condition_variable>
#include <deque>
#include <exception>
#include <filesystem>
#include <mutex>
#include <thread>

#include "assets/image.h"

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
  std::size_t written() const;

 private:
  void run();

  mutable std::mutex mutex_;
  std::condition_variable changed_;
  struct Job {
    std::filesystem::path path;
    assets::Image image;
    assets::PngEffort effort;
  };
  std::deque<Job> queue_;
  bool busy_ = false;
  bool stop_ = false;
  std::size_t written_ = 0;
  std::exception_ptr error_;
  std::thread thread_;
};

}  // namespace qs::render
