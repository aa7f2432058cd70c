// The video file sink (see video_file.h).
#include "media/video_file.h"

#include <stdexcept>
#include <string>

#include "base/atomic_file.h"
#include "media/config.h"

namespace qs::media {

VideoFileSink::VideoFileSink(std::filesystem::path path, const VideoSettings& settings)
    : path_(std::move(path)),
      encoder_(settings, path_.string()),
      worker_(
          [this](std::size_t index, assets::Image& image) {
            if (index != next_)
              throw std::logic_error(path_.string() + ": frame " + std::to_string(index) +
                                     " arrived out of order (expected " + std::to_string(next_) + ")");
            encoder_.add(image);
            ++next_;
          },
          kVideoQueueDepth) {}

void VideoFileSink::push(std::size_t index, assets::Image image) {
  worker_.push(index, std::move(image));
}

void VideoFileSink::finish() {
  worker_.finish();
  const std::string bytes = encoder_.finish();
  // One file the user asked for: flushed to disk before it replaces an older one.
  base::write_file_atomically(path_, bytes, base::Sync::Durable);
  bytes_ = bytes.size();
}

}  // namespace qs::media
