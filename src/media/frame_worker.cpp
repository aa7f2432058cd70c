// The frame worker thread (see frame_worker.h).
#include "media/frame_worker.h"

namespace qs::media {

FrameWorker::FrameWorker(std::function<void(std::size_t, assets::Image&)> consume, std::size_t depth)
    : consume_(std::move(consume)), depth_(depth ? depth : 1), thread_([this] { run(); }) {}

FrameWorker::~FrameWorker() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  changed_.notify_all();
  thread_.join();
}

void FrameWorker::push(std::size_t index, assets::Image image) {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return queue_.size() < depth_ || error_; });
  if (error_) std::rethrow_exception(error_);
  queue_.emplace_back(index, std::move(image));
  lock.unlock();
  changed_.notify_all();
}

void FrameWorker::finish() {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return (queue_.empty() && !busy_) || error_; });
  if (error_) std::rethrow_exception(error_);
}

void FrameWorker::run() {
  std::unique_lock lock(mutex_);
  for (;;) {
    changed_.wait(lock, [&] { return !queue_.empty() || stop_; });
    if (stop_) return;
    auto job = std::move(queue_.front());
    queue_.pop_front();
    busy_ = true;
    const bool failed = error_ != nullptr;  // after an error the rest is skipped, not consumed
    lock.unlock();
    changed_.notify_all();  // a slot in the queue is free
    std::exception_ptr err;
    if (!failed) {
      try {
        consume_(job.first, job.second);
      } catch (...) {
        err = std::current_exception();
      }
    }
    lock.lock();
    busy_ = false;
    if (err && !error_) error_ = err;
    changed_.notify_all();
  }
}

}  // namespace qs::media
