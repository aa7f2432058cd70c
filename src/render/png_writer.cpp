#include "render/png_writer.h"

#include "render/config.h"
#include "render/png_encode.h"

namespace qs::render {

PngWriter::PngWriter() : thread_([this] { run(); }) {}

PngWriter::~PngWriter() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  changed_.notify_all();
  thread_.join();
}

void PngWriter::push(std::filesystem::path path, assets::Image image, assets::PngEffort effort) {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return queue_.size() < kPngQueueDepth || error_; });
  if (error_) std::rethrow_exception(error_);
  queue_.push_back({std::move(path), std::move(image), effort});
  lock.unlock();
  changed_.notify_all();
}

void PngWriter::finish() {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return (queue_.empty() && !busy_) || error_; });
  if (error_) std::rethrow_exception(error_);
}

std::size_t PngWriter::written() const {
  std::lock_guard lock(mutex_);
  return written_;
}

void PngWriter::run() {
  std::unique_lock lock(mutex_);
  for (;;) {
    changed_.wait(lock, [&] { return !queue_.empty() || stop_; });
    if (queue_.empty()) return;  // stop_ and nothing left
    Job job = std::move(queue_.front());
    queue_.pop_front();
    busy_ = true;
    lock.unlock();
    changed_.notify_all();  // a slot in the queue is free
    std::exception_ptr err;
    try {
      save_frame_png(job.path, job.image, job.effort);
    } catch (...) {
      err = std::current_exception();
    }
    lock.lock();
    busy_ = false;
    if (err && !error_) error_ = err;
    if (!err) ++written_;
    changed_.notify_all();
  }
}

}  // namespace qs::render
