// MP4 (H.264), WebM (VP9) and GIF encoding through FFmpeg's libraries, into memory (see video_encode.h).
#include "media/video_encode.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <vector>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/imgutils.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include "media/config.h"
#include "media/gif_palette.h"

namespace qs::media {

std::optional<VideoFormat> video_format_for(const std::filesystem::path& path) {
  std::string e = path.extension().string();
  for (char& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (e == ".mp4") return VideoFormat::Mp4;
  if (e == ".webm") return VideoFormat::Webm;
  if (e == ".gif") return VideoFormat::Gif;
  return std::nullopt;
}

const char* codec_label(VideoFormat format) {
  switch (format) {
    case VideoFormat::Mp4:
      return "H.264";
    case VideoFormat::Webm:
      return "VP9";
    case VideoFormat::Gif:
      return "GIF";
  }
  return "?";
}

double gif_clip_bytes(const VideoSettings& s, std::size_t frames) {
  return double(frames) * s.width * s.height * 3;
}

VideoProblem video_settings_problem(const VideoSettings& s, std::size_t frames) {
  if (s.format != VideoFormat::Gif && (s.width % 2 || s.height % 2)) return VideoProblem::kOddSize;
  if (s.format == VideoFormat::Gif && gif_clip_bytes(s, frames) > double(kGifMaxClipBytes))
    return VideoProblem::kGifClipTooLarge;
  return VideoProblem::kNone;
}

double playback_fps(const VideoSettings& s) {
  const double fps = double(s.rate_num) / s.rate_den;
  return s.format == VideoFormat::Gif ? std::min(fps, 50.0) : fps;
}

namespace {

[[noreturn]] void av_fail(const std::string& name, const std::string& what, int err) {
  char buf[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(err, buf, sizeof buf);
  throw std::runtime_error(name + ": " + what + ": " + buf);
}

void av_check(int r, const std::string& name, const std::string& what) {
  if (r < 0) av_fail(name, what, r);
}

// The file being written, in memory, and one reader's or writer's position in it. The MP4 muxer seeks
// back to patch sizes, and for faststart reopens its output to read it back (io_open below).
struct MemoryFile {
  std::string bytes;
};
struct MemoryCursor {
  MemoryFile* file = nullptr;
  std::int64_t pos = 0;
};

int memory_write(void* opaque, std::uint8_t* buf, int size) {
  auto* c = static_cast<MemoryCursor*>(opaque);
  const std::size_t end = std::size_t(c->pos) + std::size_t(size);
  if (end > kVideoMaxFileBytes) return AVERROR(EFBIG);
  if (end > c->file->bytes.size()) c->file->bytes.resize(end);
  std::memcpy(c->file->bytes.data() + c->pos, buf, std::size_t(size));
  c->pos = std::int64_t(end);
  return size;
}

int memory_read(void* opaque, std::uint8_t* buf, int size) {
  auto* c = static_cast<MemoryCursor*>(opaque);
  const std::int64_t left = std::int64_t(c->file->bytes.size()) - c->pos;
  if (left <= 0) return AVERROR_EOF;
  const int n = int(std::min<std::int64_t>(left, size));
  std::memcpy(buf, c->file->bytes.data() + c->pos, std::size_t(n));
  c->pos += n;
  return n;
}

std::int64_t memory_seek(void* opaque, std::int64_t offset, int whence) {
  auto* c = static_cast<MemoryCursor*>(opaque);
  const auto size = std::int64_t(c->file->bytes.size());
  if (whence & AVSEEK_SIZE) return size;
  whence &= ~AVSEEK_FORCE;
  const std::int64_t base = whence == SEEK_SET   ? 0
                            : whence == SEEK_CUR ? c->pos
                            : whence == SEEK_END ? size
                                                 : -1;
  if (base < 0 || base + offset < 0) return AVERROR(EINVAL);
  c->pos = base + offset;
  return c->pos;
}

constexpr int kIoBufferSize = 1 << 16;

AVIOContext* memory_io(MemoryCursor* cursor, bool write) {
  auto* buffer = static_cast<unsigned char*>(av_malloc(kIoBufferSize));
  if (!buffer) return nullptr;
  AVIOContext* io = avio_alloc_context(buffer, kIoBufferSize, write ? 1 : 0, cursor, &memory_read,
                                       write ? &memory_write : nullptr, &memory_seek);
  if (!io) av_free(buffer);
  return io;
}

void free_memory_io(AVIOContext* io) {
  if (!io) return;
  av_freep(&io->buffer);
  avio_context_free(&io);
}

// The muxer's second look at its own output (MP4 faststart moves the index in front of the data):
// a reader over the same bytes, with its own position.
int open_for_reading(AVFormatContext* s, AVIOContext** pb, const char*, int flags, AVDictionary**) {
  if (flags & AVIO_FLAG_WRITE) return AVERROR(EPERM);
  auto* cursor = new MemoryCursor{static_cast<MemoryFile*>(s->opaque), 0};
  *pb = memory_io(cursor, false);
  if (!*pb) {
    delete cursor;
    return AVERROR(ENOMEM);
  }
  return 0;
}

int close_reader(AVFormatContext*, AVIOContext* pb) {
  delete static_cast<MemoryCursor*>(pb->opaque);
  free_memory_io(pb);
  return 0;
}

struct CodecChoice {
  const char* muxer;
  const char* encoder;
  AVPixelFormat pix_fmt;
};

CodecChoice codec_choice(VideoFormat f) {
  switch (f) {
    case VideoFormat::Mp4:
      return {"mp4", "libx264", AV_PIX_FMT_YUV420P};
    case VideoFormat::Webm:
      return {"webm", "libvpx-vp9", AV_PIX_FMT_YUV420P};
    case VideoFormat::Gif:
      return {"gif", "gif", AV_PIX_FMT_PAL8};
  }
  return {"", "", AV_PIX_FMT_NONE};
}

// Encoder options, each with its reason (see also config.h for the quality knobs).
AVDictionary* encoder_options(VideoFormat f) {
  AVDictionary* d = nullptr;
  if (f == VideoFormat::Mp4) {
    av_dict_set(&d, "preset", kH264Preset, 0);
    av_dict_set_int(&d, "crf", kH264Crf, 0);
  } else if (f == VideoFormat::Webm) {
    av_dict_set_int(&d, "crf", kVp9Crf, 0);  // with bit_rate 0: constant quality
    av_dict_set(&d, "deadline", "good", 0);
    av_dict_set_int(&d, "cpu-used", kVp9CpuUsed, 0);
    av_dict_set_int(&d, "row-mt", 1, 0);  // rows in parallel: VP9 is otherwise single-threaded per tile
  }
  return d;
}

}  // namespace

struct VideoEncoder::Impl {
  VideoSettings settings;
  std::string name;
  MemoryFile file;
  MemoryCursor cursor{&file, 0};
  AVFormatContext* fmt = nullptr;
  AVCodecContext* codec = nullptr;
  AVStream* stream = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;
  SwsContext* sws = nullptr;
  std::int64_t next_pts = 0;
  // GIF: the clip as RGB24, kept until finish() has built the palette from all of it.
  ColourHistogram histogram;
  std::vector<std::vector<std::uint8_t>> gif_frames;

  Impl(const VideoSettings& s, std::string n) : settings(s), name(std::move(n)) {}
  ~Impl();
  void open();
  void open_codec(const CodecChoice& choice);
  void open_muxer();
  void encode(AVFrame* f);
  void add_yuv(const assets::Image& image);
  void add_gif(const assets::Image& image);
  void encode_gif();
  std::int64_t gif_pts(std::int64_t index) const;
};

VideoEncoder::Impl::~Impl() {
  sws_freeContext(sws);
  av_packet_free(&packet);
  av_frame_free(&frame);
  avcodec_free_context(&codec);
  if (fmt) {
    free_memory_io(fmt->pb);
    fmt->pb = nullptr;
    avformat_free_context(fmt);
  }
}

void VideoEncoder::Impl::open() {
  const CodecChoice choice = codec_choice(settings.format);
  av_check(avformat_alloc_output_context2(&fmt, nullptr, choice.muxer, nullptr), name,
           std::string("cannot set up the ") + choice.muxer + " container");
  open_codec(choice);
  frame = av_frame_alloc();
  packet = av_packet_alloc();
  if (!frame || !packet) av_fail(name, "cannot allocate a frame", AVERROR(ENOMEM));
  frame->format = choice.pix_fmt;
  frame->width = int(settings.width);
  frame->height = int(settings.height);
  av_check(av_frame_get_buffer(frame, 0), name, "cannot allocate a frame");
  if (settings.format != VideoFormat::Gif) {
    // Full-range RGB in, BT.709 limited-range YUV out, tagged as such (open_codec) so players convert back.
    sws = sws_getContext(int(settings.width), int(settings.height), AV_PIX_FMT_RGBA, int(settings.width),
                         int(settings.height), choice.pix_fmt, SWS_BICUBIC | SWS_ACCURATE_RND, nullptr,
                         nullptr, nullptr);
    if (!sws) av_fail(name, "cannot set up the RGB to YUV conversion", AVERROR(EINVAL));
    const int* bt709 = sws_getCoefficients(SWS_CS_ITU709);
    sws_setColorspaceDetails(sws, bt709, 1, bt709, 0, 0, 1 << 16, 1 << 16);
  }
  open_muxer();
}

void VideoEncoder::Impl::open_codec(const CodecChoice& choice) {
  const AVCodec* c = avcodec_find_encoder_by_name(choice.encoder);
  if (!c)
    throw std::runtime_error(name + ": this FFmpeg has no " + choice.encoder +
                             " encoder (Debian's libavcodec59 has it; see tools/setup-deps.sh)");
  codec = avcodec_alloc_context3(c);
  if (!codec) av_fail(name, "cannot allocate the encoder", AVERROR(ENOMEM));
  codec->width = int(settings.width);
  codec->height = int(settings.height);
  codec->pix_fmt = choice.pix_fmt;
  codec->framerate = {settings.rate_num, settings.rate_den};
  codec->time_base = settings.format == VideoFormat::Gif ? AVRational{1, 100}
                                                         : AVRational{settings.rate_den, settings.rate_num};
  if (settings.format != VideoFormat::Gif) {
    codec->color_range = AVCOL_RANGE_MPEG;
    codec->colorspace = AVCOL_SPC_BT709;
    codec->color_primaries = AVCOL_PRI_BT709;
    // The frames hold display values, as the PNGs do; BT.709's curve is the tag every browser and
    // player shows as such (an sRGB tag, 13, is honoured less widely).
    codec->color_trc = AVCOL_TRC_BT709;
    codec->bit_rate = 0;
  }
  if (fmt->oformat->flags & AVFMT_GLOBALHEADER) codec->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  AVDictionary* opts = encoder_options(settings.format);
  const int r = avcodec_open2(codec, c, &opts);
  av_dict_free(&opts);
  av_check(r, name, std::string("cannot open the ") + choice.encoder + " encoder");
}

void VideoEncoder::Impl::open_muxer() {
  stream = avformat_new_stream(fmt, nullptr);
  if (!stream) av_fail(name, "cannot add the video stream", AVERROR(ENOMEM));
  av_check(avcodec_parameters_from_context(stream->codecpar, codec), name, "cannot describe the stream");
  stream->time_base = codec->time_base;
  stream->avg_frame_rate = codec->framerate;
  fmt->opaque = &file;
  fmt->io_open = &open_for_reading;
  fmt->io_close2 = &close_reader;
  fmt->pb = memory_io(&cursor, true);
  if (!fmt->pb) av_fail(name, "cannot allocate the output buffer", AVERROR(ENOMEM));
  fmt->flags |= AVFMT_FLAG_CUSTOM_IO;
  fmt->url = av_strdup(name.c_str());
  AVDictionary* opts = nullptr;
  // The index (moov) in front of the frames: a browser starts playing before the whole file is loaded.
  if (settings.format == VideoFormat::Mp4) av_dict_set(&opts, "movflags", "+faststart", 0);
  const int r = avformat_write_header(fmt, &opts);
  av_dict_free(&opts);
  av_check(r, name, "cannot write the container header");
}

// Sends one frame (nullptr: the end) and writes every packet the encoder has ready.
void VideoEncoder::Impl::encode(AVFrame* f) {
  av_check(avcodec_send_frame(codec, f), name, "the encoder refused a frame");
  for (;;) {
    const int r = avcodec_receive_packet(codec, packet);
    if (r == AVERROR(EAGAIN) || r == AVERROR_EOF) return;
    av_check(r, name, "encoding failed");
    av_packet_rescale_ts(packet, codec->time_base, stream->time_base);
    packet->stream_index = stream->index;
    av_check(av_interleaved_write_frame(fmt, packet), name, "cannot write a frame");
  }
}

void VideoEncoder::Impl::add_yuv(const assets::Image& image) {
  av_check(av_frame_make_writable(frame), name, "cannot reuse the frame");
  const std::uint8_t* src[1] = {image.rgba.data()};
  const int stride[1] = {int(image.width) * 4};
  sws_scale(sws, src, stride, 0, int(image.height), frame->data, frame->linesize);
  frame->pts = next_pts++;
  encode(frame);
}

void VideoEncoder::Impl::add_gif(const assets::Image& image) {
  std::vector<std::uint8_t> rgb(std::size_t(image.width) * image.height * 3);
  for (std::size_t i = 0, n = rgb.size() / 3; i < n; ++i) std::memcpy(&rgb[i * 3], &image.rgba[i * 4], 3);
  histogram.add(rgb);
  gif_frames.push_back(std::move(rgb));
}

// GIF delays are whole centiseconds: frame i starts at round(i * 100 / fps) cs, at least 2 cs after the
// previous one (browsers stretch shorter delays to 10 cs).
std::int64_t VideoEncoder::Impl::gif_pts(std::int64_t index) const {
  const std::int64_t t = std::llround(double(index) * 100.0 * settings.rate_den / settings.rate_num);
  return std::max(t, 2 * index);
}

void VideoEncoder::Impl::encode_gif() {
  // 255 colours: index 255 is never drawn, so FFmpeg's encoder always finds an index unused in the frame
  // with which to mark pixels unchanged since the previous frame as transparent (smaller files; it
  // gives that up for a frame that uses all 256).
  PaletteDitherer ditherer(median_cut_palette(histogram, 255));
  for (std::size_t i = 0; i < gif_frames.size(); ++i) {
    const std::vector<std::uint8_t> idx =
        ditherer.dither(gif_frames[i], int(settings.width), int(settings.height));
    std::vector<std::uint8_t>().swap(gif_frames[i]);
    av_check(av_frame_make_writable(frame), name, "cannot reuse the frame");
    for (std::uint32_t y = 0; y < settings.height; ++y)
      std::memcpy(frame->data[0] + std::size_t(y) * std::size_t(frame->linesize[0]),
                  &idx[std::size_t(y) * settings.width], settings.width);
    auto* pal = reinterpret_cast<std::uint32_t*>(frame->data[1]);
    std::fill(pal, pal + 256, 0u);
    for (std::size_t c = 0; c < ditherer.palette().size(); ++c) {
      const Rgb& p = ditherer.palette()[c];
      pal[c] = 0xFF000000u | std::uint32_t(p[0]) << 16 | std::uint32_t(p[1]) << 8 | p[2];
    }
    frame->pts = gif_pts(std::int64_t(i));
    encode(frame);
  }
}

VideoEncoder::VideoEncoder(const VideoSettings& settings, std::string name)
    : impl_(std::make_unique<Impl>(settings, std::move(name))) {
  if (video_settings_problem(settings, 0) != VideoProblem::kNone)
    throw std::invalid_argument(impl_->name + ": " + codec_label(settings.format) +
                                " needs an even width and height (yuv420p)");
  av_log_set_level(AV_LOG_ERROR);  // x264's and libvpx's statistics are noise on the user's terminal
  impl_->open();
}

VideoEncoder::~VideoEncoder() = default;

void VideoEncoder::add(const assets::Image& frame) {
  if (frame.width != impl_->settings.width || frame.height != impl_->settings.height ||
      frame.rgba.size() != std::size_t(frame.width) * frame.height * 4)
    throw std::invalid_argument(impl_->name + ": a frame of " + std::to_string(frame.width) + "x" +
                                std::to_string(frame.height) + " does not match the video's size");
  if (impl_->settings.format == VideoFormat::Gif)
    impl_->add_gif(frame);
  else
    impl_->add_yuv(frame);
}

std::string VideoEncoder::finish() {
  if (impl_->settings.format == VideoFormat::Gif) {
    impl_->encode_gif();
    // The muxer learns a frame's delay from the next frame's start; the last one's is given here, so
    // the loop lasts frames / fps (the muxer would repeat the previous delay).
    const auto n = std::int64_t(impl_->gif_frames.size());
    if (n > 0)
      av_check(
          av_opt_set_int(impl_->fmt->priv_data, "final_delay", impl_->gif_pts(n) - impl_->gif_pts(n - 1), 0),
          impl_->name, "cannot set the GIF's last delay");
  }
  impl_->encode(nullptr);
  av_check(av_write_trailer(impl_->fmt), impl_->name, "cannot finish the container");
  avio_flush(impl_->fmt->pb);
  if (impl_->fmt->pb->error < 0) av_fail(impl_->name, "cannot write the file", impl_->fmt->pb->error);
  return std::move(impl_->file.bytes);
}

}  // namespace qs::media
