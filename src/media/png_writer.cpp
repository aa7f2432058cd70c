// The PNG writer (see png_writer.h): FrameWorker's queue and thread, with each image's file name.
#include "media/png_writer.h"

#include <stdexcept>
#include <string>

#include "media/config.h"
#include "media/png_encode.h"

namespace qs::media {
namespace {
// Written images' pixel buffers kept for the capture loop to refill: it takes one per frame as the
// worker gives one back per file, so two cover the handover; more would only hold memory.
constexpr std::size_t kSpareBuffers = 2;
}  // namespace

PngWriter::PngWriter()
    : worker_([this](std::size_t, assets::Image& image) { write(image); }, kPngQueueDepth) {}

PngWriter::~PngWriter() {
  try {
    worker_.finish();
  } catch (...) {  // reported by finish() to callers that want it; a destructor must not throw
  }
}

void PngWriter::push(std::filesystem::path path, assets::Image image, PngEncoding encoding) {
  {
    const std::lock_guard lock(mutex_);
    files_.push_back({std::move(path), encoding});
  }
  worker_.push(0, std::move(image));
}

void PngWriter::finish() {
  worker_.finish();
}

void PngWriter::write(assets::Image& image) {
  File file;
  {
    const std::lock_guard lock(mutex_);
    file = std::move(files_.front());
    files_.pop_front();
  }
  save_frame_png(file.path, image, file.encoding, scratch_);
  const std::lock_guard lock(mutex_);
  if (spares_.size() < kSpareBuffers) spares_.push_back(std::move(image.rgba));
}

std::vector<std::uint8_t> PngWriter::spare_pixels() {
  const std::lock_guard lock(mutex_);
  if (spares_.empty()) return {};
  std::vector<std::uint8_t> v = std::move(spares_.back());
  spares_.pop_back();
  return v;
}

void PngFilesSink::push(std::size_t index, assets::Image image) {
  if (index >= paths_.size())
    throw std::logic_error("PngFilesSink: frame " + std::to_string(index) + " has no file name");
  writer_.push(paths_[index], std::move(image), encoding_);
}

}  // namespace qs::media
