// Videos, GIF palettes and contact sheets without a GPU: the median cut and Floyd–Steinberg against
// values worked out by hand, MP4/WebM/GIF round trips through FFmpeg's own decoders, the sinks'
// failure paths (nothing at the final name, no temporary), and the contact sheet's layout and labels.
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libswscale/swscale.h>
}

#include "base/atomic_file.h"
#include "media/contact_sheet.h"
#include "media/frame_worker.h"
#include "media/gif_palette.h"
#include "media/text_stamp.h"
#include "media/video_encode.h"
#include "media/video_file.h"
#include "support/files.h"

namespace qs::media {
namespace {

namespace fs = std::filesystem;

std::vector<std::uint8_t> solid_rgb(int w, int h, Rgb c) {
  std::vector<std::uint8_t> px(std::size_t(w) * std::size_t(h) * 3);
  for (std::size_t i = 0; i < px.size(); i += 3) std::memcpy(&px[i], c.data(), 3);
  return px;
}

TEST(GifPalette, FewColoursComeBackExactlyAndDitherWithoutError) {
  // 8 colours, each in its own 5-bit bin: every box ends as one bin, whose mean is the colour itself.
  const std::vector<Rgb> colours = {{0, 0, 0},     {255, 255, 255}, {200, 16, 40},  {16, 200, 40},
                                    {40, 16, 200}, {128, 128, 128}, {250, 250, 10}, {90, 60, 30}};
  std::vector<std::uint8_t> rgb;
  for (int row = 0; row < 8; ++row)
    for (const Rgb& c : colours) rgb.insert(rgb.end(), c.begin(), c.end());
  ColourHistogram h;
  h.add(rgb);
  std::vector<Rgb> palette = median_cut_palette(h, 255);
  ASSERT_EQ(palette.size(), colours.size());
  for (const Rgb& c : colours) EXPECT_NE(std::find(palette.begin(), palette.end(), c), palette.end());
  PaletteDitherer d(palette);
  const std::vector<std::uint8_t> idx = d.dither(rgb, 8, 8);
  for (std::size_t i = 0; i < idx.size(); ++i) EXPECT_EQ(palette[idx[i]], colours[i % 8]) << i;
}

TEST(GifPalette, MedianCutSplitsAtThePixelMedianAndAveragesEachHalf) {
  // Reds 0, 8, 200, 248, 100 pixels each: red is the widest channel, the median falls after 8, and
  // the halves' means are (0 + 8) / 2 = 4 and (200 + 248) / 2 = 224.
  std::vector<std::uint8_t> rgb;
  for (int red : {0, 8, 200, 248})
    for (int i = 0; i < 100; ++i) rgb.insert(rgb.end(), {std::uint8_t(red), 0, 0});
  ColourHistogram h;
  h.add(rgb);
  const std::vector<Rgb> two = median_cut_palette(h, 2);
  ASSERT_EQ(two.size(), 2u);
  EXPECT_EQ(two[0], (Rgb{4, 0, 0}));
  EXPECT_EQ(two[1], (Rgb{224, 0, 0}));
  EXPECT_EQ(median_cut_palette(ColourHistogram(), 16), (std::vector<Rgb>{{0, 0, 0}}));
  EXPECT_THROW(median_cut_palette(h, 0), std::invalid_argument);
}

TEST(GifPalette, FloydSteinbergKeepsTheMeanOfAFlatGrey) {
  // Grey 64 on a black/white palette: a quarter of the pixels white (64 / 255 = 0.251), spread out:
  // every 8x8 block holds some white (plain thresholding would give none).
  const int w = 64, hgt = 64;
  PaletteDitherer d({{0, 0, 0}, {255, 255, 255}});
  const std::vector<std::uint8_t> idx = d.dither(solid_rgb(w, hgt, {64, 64, 64}), w, hgt);
  std::size_t white = 0;
  for (std::uint8_t i : idx) white += i;
  EXPECT_NEAR(double(white) / idx.size(), 64.0 / 255.0, 0.01);
  for (int by = 0; by < hgt; by += 8)
    for (int bx = 0; bx < w; bx += 8) {
      int n = 0;
      for (int y = by; y < by + 8; ++y)
        for (int x = bx; x < bx + 8; ++x) n += idx[std::size_t(y * w + x)];
      EXPECT_GT(n, 0) << bx << "," << by;
    }
}

// A test clip: a horizontal gradient with a white square moving right, frame i of n.
assets::Image test_frame(std::uint32_t w, std::uint32_t h, int i) {
  assets::Image img{w, h, std::vector<std::uint8_t>(std::size_t(w) * h * 4)};
  for (std::uint32_t y = 0; y < h; ++y)
    for (std::uint32_t x = 0; x < w; ++x) {
      std::uint8_t* p = &img.rgba[(std::size_t(y) * w + x) * 4];
      const bool square = x >= std::uint32_t(4 + 3 * i) && x < std::uint32_t(20 + 3 * i) && y >= 12 && y < 28;
      p[0] = square ? 250 : std::uint8_t(40 + 150 * x / w);
      p[1] = square ? 250 : std::uint8_t(60 + 100 * y / h);
      p[2] = square ? 250 : 120;
      p[3] = 255;
    }
  return img;
}

// What FFmpeg's demuxer and decoder make of a file: the stream's codec, size and rate, and every frame
// as RGB24.
struct Decoded {
  std::string codec;
  int width = 0, height = 0;
  AVRational rate{0, 1};
  std::vector<std::vector<std::uint8_t>> frames;
};

void keep_frame(const AVFrame* f, Decoded& out) {
  SwsContext* sws =
      sws_getContext(f->width, f->height, AVPixelFormat(f->format), f->width, f->height, AV_PIX_FMT_RGB24,
                     SWS_BICUBIC | SWS_ACCURATE_RND, nullptr, nullptr, nullptr);
  ASSERT_NE(sws, nullptr);
  // Convert back with the matrix and range the stream is tagged with.
  const int* coeffs = sws_getCoefficients(f->colorspace == AVCOL_SPC_BT709 ? SWS_CS_ITU709 : SWS_CS_DEFAULT);
  sws_setColorspaceDetails(sws, coeffs, f->color_range == AVCOL_RANGE_JPEG, coeffs, 1, 0, 1 << 16, 1 << 16);
  std::vector<std::uint8_t> rgb(std::size_t(f->width) * std::size_t(f->height) * 3);
  std::uint8_t* dst[1] = {rgb.data()};
  const int stride[1] = {f->width * 3};
  sws_scale(sws, f->data, f->linesize, 0, f->height, dst, stride);
  sws_freeContext(sws);
  out.frames.push_back(std::move(rgb));
}

Decoded decode(const fs::path& file) {
  Decoded out;
  AVFormatContext* fmt = nullptr;
  if (avformat_open_input(&fmt, file.c_str(), nullptr, nullptr) < 0) throw std::runtime_error("cannot open");
  avformat_find_stream_info(fmt, nullptr);
  const AVStream* st = fmt->streams[0];
  const AVCodec* codec = avcodec_find_decoder(st->codecpar->codec_id);
  AVCodecContext* cc = avcodec_alloc_context3(codec);
  avcodec_parameters_to_context(cc, st->codecpar);
  avcodec_open2(cc, codec, nullptr);
  out.codec = codec->name;
  out.width = st->codecpar->width;
  out.height = st->codecpar->height;
  out.rate = st->avg_frame_rate;
  AVPacket* pkt = av_packet_alloc();
  AVFrame* f = av_frame_alloc();
  auto drain = [&] {
    while (avcodec_receive_frame(cc, f) == 0) keep_frame(f, out);
  };
  while (av_read_frame(fmt, pkt) >= 0) {
    avcodec_send_packet(cc, pkt);
    av_packet_unref(pkt);
    drain();
  }
  avcodec_send_packet(cc, nullptr);
  drain();
  av_frame_free(&f);
  av_packet_free(&pkt);
  avcodec_free_context(&cc);
  avformat_close_input(&fmt);
  return out;
}

// Peak signal-to-noise ratio of RGB24 `got` against the RGB of RGBA `want`, in dB.
double psnr(const std::vector<std::uint8_t>& got, const assets::Image& want) {
  double se = 0;
  const std::size_t n = std::size_t(want.width) * want.height;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t ch = 0; ch < 3; ++ch) {
      const double d = double(got[i * 3 + ch]) - want.rgba[i * 4 + ch];
      se += d * d;
    }
  const double mse = se / double(n * 3);
  return mse == 0 ? 99.0 : 10.0 * std::log10(255.0 * 255.0 / mse);
}

struct RoundTrip {
  VideoFormat format;
  const char* codec;
  double min_psnr;  // first and last frame against the encoder's input
};

class VideoRoundTrip : public ::testing::TestWithParam<RoundTrip> {};

// 12 frames of 64x48 at 30 fps: the demuxer reports the codec, size and rate, the decoder gives back
// 12 frames, and the first and last look like the input. Tolerances: H.264 at CRF 20 and VP9 at CRF 32
// keep this clip above 34 dB (measured ~40); a GIF dithered onto 255 colours, above 30 dB (measured
// ~38). Swapping the first and last frame, or an off-by-one frame, falls to ~18 dB.
TEST_P(VideoRoundTrip, DecodesToTheFramesThatWentIn) {
  const RoundTrip& p = GetParam();
  test::ScratchDir dir("video_roundtrip");
  const fs::path file = dir.path() / (std::string("clip") + (p.format == VideoFormat::Mp4    ? ".mp4"
                                                             : p.format == VideoFormat::Webm ? ".webm"
                                                                                             : ".gif"));
  constexpr int kFrames = 12;
  {
    VideoFileSink sink(file, {p.format, 64, 48, 30, 1});
    for (int i = 0; i < kFrames; ++i) sink.push(std::size_t(i), test_frame(64, 48, i));
    sink.finish();
    EXPECT_EQ(sink.bytes_written(), fs::file_size(file));
  }
  const Decoded d = decode(file);
  EXPECT_EQ(d.codec, p.codec);
  EXPECT_EQ(d.width, 64);
  EXPECT_EQ(d.height, 48);
  ASSERT_EQ(d.frames.size(), std::size_t(kFrames));
  if (p.format != VideoFormat::Gif) {
    EXPECT_EQ(av_cmp_q(d.rate, AVRational{30, 1}), 0) << d.rate.num << "/" << d.rate.den;
  }
  const assets::Image first = test_frame(64, 48, 0), last = test_frame(64, 48, kFrames - 1);
  EXPECT_GE(psnr(d.frames.front(), first), p.min_psnr);
  EXPECT_GE(psnr(d.frames.back(), last), p.min_psnr);
  EXPECT_LT(psnr(d.frames.back(), first), p.min_psnr - 6);  // the frames are told apart
  EXPECT_EQ(dir.entry_count(), 1u);                         // no temporary left beside the file
}

INSTANTIATE_TEST_SUITE_P(Formats, VideoRoundTrip,
                         ::testing::Values(RoundTrip{VideoFormat::Mp4, "h264", 34.0},
                                           RoundTrip{VideoFormat::Webm, "vp9", 34.0},
                                           RoundTrip{VideoFormat::Gif, "gif", 30.0}),
                         [](const auto& info) { return std::string(info.param.codec); });

TEST(VideoEncode, FormatsAndSettingsProblems) {
  EXPECT_EQ(video_format_for("a/loop.MP4"), VideoFormat::Mp4);
  EXPECT_EQ(video_format_for("loop.webm"), VideoFormat::Webm);
  EXPECT_EQ(video_format_for("loop.gif"), VideoFormat::Gif);
  EXPECT_EQ(video_format_for("loop.mkv"), std::nullopt);
  EXPECT_EQ(video_format_for("frames"), std::nullopt);
  EXPECT_EQ(video_settings_problem({VideoFormat::Mp4, 160, 120, 60, 1}, 30), VideoProblem::kNone);
  EXPECT_EQ(video_settings_problem({VideoFormat::Mp4, 161, 120, 60, 1}, 30), VideoProblem::kOddSize);
  EXPECT_EQ(video_settings_problem({VideoFormat::Webm, 160, 121, 60, 1}, 30), VideoProblem::kOddSize);
  EXPECT_EQ(video_settings_problem({VideoFormat::Gif, 161, 121, 60, 1}, 30), VideoProblem::kNone);
  // 1000 frames of 800x600 RGB are 1373 MiB: over the 1024 MiB that a GIF's clip may hold;
  // 746 frames are just over it, 745 just under.
  EXPECT_EQ(gif_clip_bytes({VideoFormat::Gif, 800, 600, 60, 1}, 1000), 1000.0 * 800 * 600 * 3);
  EXPECT_EQ(video_settings_problem({VideoFormat::Gif, 800, 600, 60, 1}, 1000),
            VideoProblem::kGifClipTooLarge);
  EXPECT_EQ(video_settings_problem({VideoFormat::Gif, 800, 600, 60, 1}, 746), VideoProblem::kGifClipTooLarge);
  EXPECT_EQ(video_settings_problem({VideoFormat::Gif, 800, 600, 60, 1}, 745), VideoProblem::kNone);
  // An odd size does not matter to the GIF encoder, nor a huge clip to H.264.
  EXPECT_EQ(video_settings_problem({VideoFormat::Mp4, 800, 600, 60, 1}, 1000), VideoProblem::kNone);
  EXPECT_EQ(playback_fps({VideoFormat::Gif, 64, 48, 60, 1}), 50.0);
  EXPECT_EQ(playback_fps({VideoFormat::Gif, 64, 48, 30, 1}), 30.0);
  EXPECT_EQ(playback_fps({VideoFormat::Mp4, 64, 48, 60000, 1001}), 60000.0 / 1001);
}

// The atomic writer's system calls, replaced for one test and restored after it.
struct FailingWrites {
  base::detail::WriterCalls saved = base::detail::writer_calls();
  explicit FailingWrites(int err) {
    static int error;
    error = err;
    base::detail::writer_calls().write = [](int, const void*, std::size_t) -> long {
      errno = error;
      return -1;
    };
  }
  ~FailingWrites() { base::detail::writer_calls() = saved; }
};

TEST(VideoFileSink, AFailedWriteLeavesNoFileAndNoTemporary) {
  test::ScratchDir dir("video_fail");
  const fs::path file = dir.path() / "loop.mp4";
  VideoFileSink sink(file, {VideoFormat::Mp4, 64, 48, 30, 1});
  for (int i = 0; i < 3; ++i) sink.push(std::size_t(i), test_frame(64, 48, i));
  std::string what;
  {
    FailingWrites full(ENOSPC);
    try {
      sink.finish();
    } catch (const std::runtime_error& e) {
      what = e.what();
    }
  }
  EXPECT_NE(what.find(file.string()), std::string::npos) << what;
  EXPECT_NE(what.find(std::strerror(ENOSPC)), std::string::npos) << what;
  EXPECT_EQ(dir.entry_count(), 0u);
}

TEST(VideoFileSink, AFrameTheEncoderRefusesFailsTheCaptureAndWritesNothing) {
  test::ScratchDir dir("video_badframe");
  const fs::path file = dir.path() / "loop.webm";
  std::string what;
  try {
    VideoFileSink sink(file, {VideoFormat::Webm, 64, 48, 30, 1});
    sink.push(0, test_frame(64, 48, 0));
    sink.push(1, test_frame(32, 24, 1));  // the wrong size: refused on the worker thread
    for (int i = 2; i < 20; ++i) sink.push(std::size_t(i), test_frame(64, 48, i));
    sink.finish();
  } catch (const std::invalid_argument& e) {
    what = e.what();
  }
  EXPECT_NE(what.find("32x24 does not match"), std::string::npos) << what;
  EXPECT_EQ(dir.entry_count(), 0u);
}

TEST(FrameWorker, ConsumesInOrderAndStopsAtTheFirstError) {
  std::vector<std::size_t> seen;
  FrameWorker w(
      [&](std::size_t i, assets::Image&) {
        if (i == 3) throw std::runtime_error("frame 3 failed");
        seen.push_back(i);
      },
      2);
  std::string what;
  try {
    for (std::size_t i = 0; i < 50; ++i) w.push(i, {});
    w.finish();
  } catch (const std::runtime_error& e) {
    what = e.what();
  }
  EXPECT_EQ(what, "frame 3 failed");
  EXPECT_EQ(seen, (std::vector<std::size_t>{0, 1, 2}));
}

std::vector<std::string> labels(std::size_t n, const std::string& text = "t") {
  return std::vector<std::string>(n, text);
}

TEST(ContactSheet, LayoutByHand) {
  // 3 frames of 40x30 in 2 columns: 2 rows; text scale 1, margin 4, label strip text_height(1) + 4.
  const ContactSheetLayout l = contact_sheet_layout(40, 30, labels(3), 2);
  EXPECT_EQ(l.columns, 2);
  EXPECT_EQ(l.rows, 2);
  EXPECT_EQ(l.scale, 1);
  EXPECT_EQ(l.margin, 4);
  EXPECT_EQ(l.cell_width, 40);
  EXPECT_EQ(l.label_height, text_height(1) + 4);
  EXPECT_EQ(l.width, 2u * 40 + 3 * 4);
  EXPECT_EQ(l.height, 2u * (30 + std::uint64_t(l.label_height)) + 3 * 4);
  // A label wider than the frame widens every cell: 10 glyphs of 7 px and 1 px either side.
  EXPECT_EQ(contact_sheet_layout(40, 30, {"t", "t = 2.00 s"}, 2).cell_width, 72);
  EXPECT_EQ(contact_sheet_layout(40, 30, labels(10), 0).columns, 4);  // ceil(sqrt(10))
  EXPECT_EQ(contact_sheet_layout(40, 30, labels(3), 8).columns, 3);   // never more columns than frames
  EXPECT_EQ(contact_sheet_layout(800, 600, labels(8), 8).scale, 3);   // 800 / 400 + 1
  EXPECT_TRUE(contact_sheet_fits(l));
  // 480 frames of 800x600 in 22 columns (scale 3, margin 12): 17876 px wide, over 16384 px a side.
  EXPECT_FALSE(contact_sheet_fits(contact_sheet_layout(800, 600, labels(480), 0)));
}

TEST(ContactSheet, LabelsAreTheTimes) {
  EXPECT_EQ(time_label(0.0), "t = 0.00 s");
  EXPECT_EQ(time_label(1.25), "t = 1.25 s");
  EXPECT_EQ(time_label(double(0.1f)), "t = 0.10 s");  // a float time that is 0.1 to float precision
  EXPECT_EQ(time_label(1.0 / 60.0), "t = 0.017 s");
}

TEST(ContactSheet, FramesLandInTheirCellsWithTheirLabelBelow) {
  const ContactSheetLayout l = contact_sheet_layout(40, 30, labels(3, "0.5 s"), 2);
  ContactSheet sheet(l, labels(3, "0.5 s"));
  const auto px = [&](std::size_t x, std::size_t y) { return &sheet.image().rgba[(y * l.width + x) * 4]; };
  const std::uint8_t background = px(0, 0)[0];
  for (std::size_t i = 0; i < 3; ++i) {
    assets::Image f{40, 30, std::vector<std::uint8_t>(40 * 30 * 4, 0)};
    for (std::size_t p = 0; p < f.rgba.size(); p += 4)
      f.rgba[p] = std::uint8_t(100 + 50 * i), f.rgba[p + 3] = 255;
    sheet.place(i, f);
  }
  // Frame 2 is the first cell of the second row; its corners hold its colour, the margin does not.
  const std::size_t row2 = 4 + 30 + std::size_t(l.label_height) + 4;
  EXPECT_EQ(px(4, 4)[0], 100);
  EXPECT_EQ(px(4 + 40 + 4, 4)[0], 150);
  EXPECT_EQ(px(4, row2)[0], 200);
  EXPECT_EQ(px(43, row2 + 29)[0], 200);
  EXPECT_EQ(px(3, row2)[0], background);
  // Some label ink in the strip under frame 0, none in the empty fourth cell's.
  int ink = 0, empty = 0;
  for (std::size_t y = 34; y < 34 + std::size_t(l.label_height); ++y)
    for (std::size_t x = 4; x < 44; ++x) {
      ink += px(x, y)[0] != background;
      empty += px(x + 44, y + row2 - 4)[0] != background;
    }
  EXPECT_GT(ink, 20);
  EXPECT_EQ(empty, 0);
  EXPECT_THROW(sheet.place(3, assets::Image{40, 30, std::vector<std::uint8_t>(40 * 30 * 4)}),
               std::invalid_argument);
}

TEST(ContactSheet, AFrameNarrowerThanItsLabelIsCentred) {
  const std::vector<std::string> wide = {"t = 2.00 s"};  // 72 px with its padding, the frame 40
  ContactSheet sheet(contact_sheet_layout(40, 30, wide, 1), wide);
  sheet.place(0, assets::Image{40, 30, std::vector<std::uint8_t>(40 * 30 * 4, 255)});
  const auto red = [&](std::size_t x, std::size_t y) {
    return sheet.image().rgba[(y * sheet.image().width + x) * 4];
  };
  EXPECT_EQ(sheet.image().width, 4u + 72 + 4);
  EXPECT_NE(red(19, 4), 255);  // 4 + (72 - 40) / 2 = 20 is the frame's first column
  EXPECT_EQ(red(20, 4), 255);
  EXPECT_EQ(red(59, 33), 255);
  EXPECT_NE(red(60, 33), 255);
}

}  // namespace
}  // namespace qs::media
