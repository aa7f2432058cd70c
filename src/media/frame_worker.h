// One worker thread that consumes captured frames in order from a bounded queue, so that a video
// encoder or a contact sheet runs beside the render loop instead of after each frame.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <utility>

#include "assets/image.h"

namespace qs::media {

class FrameWorker {
 public:
  // `consume` runs on the worker thread, once per pushed frame, in push order. At most `depth` frames
  // wait in the queue: push() blocks while it is full.
  FrameWorker(std::function<void(std::size_t, assets::Image&)> consume, std::size_t depth);
  // Stops at once: frames still queued are dropped, errors are dropped (call finish() to see them).
  ~FrameWorker();
  FrameWorker(const FrameWorker&) = delete;
  FrameWorker& operator=(const FrameWorker&) = delete;

  // Queues one frame. Rethrows an earlier consume's error (and drops the frame).
  void push(std::size_t index, assets::Image image);
  // Waits until every queued frame is consumed; rethrows the first error.
  void finish();

 private:
  void run();

  std::function<void(std::size_t, assets::Image&)> consume_;
  std::size_t depth_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<std::pair<std::size_t, assets::Image>> queue_;
  bool busy_ = false;
  bool stop_ = false;
  std::exception_ptr error_;
  std::thread thread_;  // last: it starts once everything above exists
};

}  // namespace qs::media
