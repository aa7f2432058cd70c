// Video files from rendered RGBA frames through FFmpeg's libraries (libavcodec, libavformat,
// libswscale): MP4 with H.264 (libx264), WebM with VP9 (libvpx), and GIF with one palette for the whole
// clip, Floyd–Steinberg dithered (media/gif_palette.h). The file is built in memory and returned as
// bytes, so the caller writes it atomically and a failed encode leaves nothing on disk.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "assets/image.h"

namespace qs::media {

enum class VideoFormat { Mp4, Webm, Gif };

// The format a file name asks for, by its extension (case-insensitive): .mp4, .webm, .gif.
std::optional<VideoFormat> video_format_for(const std::filesystem::path& path);
// "H.264", "VP9", "GIF".
const char* codec_label(VideoFormat format);

struct VideoSettings {
  VideoFormat format = VideoFormat::Mp4;
  std::uint32_t width = 0, height = 0;
  // Frames per second as a fraction (num / den > 0).
  int rate_num = 60, rate_den = 1;
};

// What keeps the encoder from taking some settings (the caller words it for its user).
enum class VideoProblem {
  kNone,
  // H.264 and VP9 are written as yuv420p (what browsers play), which halves the chroma resolution, so
  // width and height must be even.
  kOddSize,
  // A GIF's palette is built from the whole clip, which is kept in memory: over kGifMaxClipBytes.
  kGifClipTooLarge,
};
VideoProblem video_settings_problem(const VideoSettings& settings, std::size_t frames);
// The bytes a GIF's clip of `frames` frames holds as RGB until its palette is built.
double gif_clip_bytes(const VideoSettings& settings, std::size_t frames);
// The rate the file plays at: rate_num / rate_den, at most 50 for a GIF (GIF frame delays are whole
// hundredths of a second and browsers slow delays under 2 down to 10, so a faster GIF is written at 50).
double playback_fps(const VideoSettings& settings);

// Encodes frames one by one. Contract: video_settings_problem(settings, 0) is kNone; every frame is
// width x height RGBA8 (alpha is ignored), given in display order. Throws std::runtime_error naming
// `name` (the output file, for messages only) when FFmpeg refuses or fails.
class VideoEncoder {
 public:
  VideoEncoder(const VideoSettings& settings, std::string name);
  ~VideoEncoder();
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  void add(const assets::Image& frame);
  // Flushes the encoder and the container; returns the whole file. Call once, after the last frame.
  std::string finish();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace qs::media
