// The frame PNG encoder (media/png_encode.h: libdeflate, or PAETH + run-only deflate for kPaethRuns):
// every file decodes (with libspng, the reader the project uses) to exactly the pixels that were
// encoded, for every filter the encoder picks, as RGB when every pixel is opaque and RGBA otherwise.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <random>
#include <string>

#include <unistd.h>

#include "assets/image.h"
#include "media/png_encode.h"

namespace {

using qs::assets::Image;
using qs::media::PngEncoding;

// Noise, flat areas and gradients, so that the per-row filter choice uses more than one filter.
Image test_image(std::uint32_t w, std::uint32_t h, bool opaque, std::uint32_t seed) {
  Image img{w, h, std::vector<std::uint8_t>(std::size_t(w) * h * 4)};
  std::mt19937 rng(seed);
  for (std::uint32_t y = 0; y < h; ++y)
    for (std::uint32_t x = 0; x < w; ++x) {
      std::uint8_t* p = &img.rgba[(std::size_t(y) * w + x) * 4];
      const std::uint32_t band = y % 4;
      for (int c = 0; c < 3; ++c)
        p[c] = band == 0   ? std::uint8_t(rng())
               : band == 1 ? std::uint8_t(x * (c + 1) + y)
               : band == 2 ? std::uint8_t(200)
                           : std::uint8_t((x * x + y * c) >> 2);
      p[3] = opaque ? 255 : std::uint8_t(rng());
    }
  return img;
}

// Colour type in the IHDR chunk: 8 bytes signature, 4 length, 4 "IHDR", 4 width, 4 height, 1 depth.
int colour_type(const std::vector<std::uint8_t>& png) {
  return png.size() > 25 ? png[25] : -1;
}

Image decode(const std::vector<std::uint8_t>& png, const std::string& name) {
  // CTest runs each test (and each parameter) in its own process, in parallel: the name carries the pid.
  const std::filesystem::path path = std::filesystem::temp_directory_path() /
                                     ("qs_png_encode_" + name + "_" + std::to_string(::getpid()) + ".png");
  {
    std::FILE* f = std::fopen(path.c_str(), "wb");
    EXPECT_NE(f, nullptr);
    if (!f) return {};
    std::fwrite(png.data(), 1, png.size(), f);
    std::fclose(f);
  }
  Image img = qs::assets::load_png(path);
  std::filesystem::remove(path);
  return img;
}

class PngEncode : public ::testing::TestWithParam<PngEncoding> {};

TEST_P(PngEncode, OpaqueImagesAreRgbAndDecodeToTheSamePixels) {
  for (auto [w, h] : {std::pair{1u, 1u}, std::pair{37u, 23u}, std::pair{256u, 9u}}) {
    const Image img = test_image(w, h, true, w * 31 + h);
    const std::vector<std::uint8_t> png = qs::media::encode_frame_png(img, GetParam());
    EXPECT_EQ(colour_type(png), 2) << w << "x" << h;
    const Image back = decode(png, "rgb");
    EXPECT_EQ(back.width, w);
    EXPECT_EQ(back.height, h);
    EXPECT_TRUE(back.rgba == img.rgba) << w << "x" << h << ": decoded pixels differ";
  }
}

TEST_P(PngEncode, TranslucentImagesKeepAlpha) {
  const Image img = test_image(41, 17, false, 7);
  const std::vector<std::uint8_t> png = qs::media::encode_frame_png(img, GetParam());
  EXPECT_EQ(colour_type(png), 6);
  EXPECT_TRUE(decode(png, "rgba").rgba == img.rgba);
}

// A reviewed golden frame (what the renderer writes): same pixels back, and smaller than libspng's file
// at the matching effort (its Fast for kPaethRuns, its Small for kBestFilterLevel6), which is what
// replacing it is for.
TEST_P(PngEncode, RenderedFrameRoundTripsAndIsSmallerThanLibspng) {
  const Image frame = qs::assets::load_png(QS_TEST_GOLDEN_DIR "/t1.png");
  const std::vector<std::uint8_t> png = qs::media::encode_frame_png(frame, GetParam());
  EXPECT_TRUE(decode(png, "frame").rgba == frame.rgba);
  const auto spng =
      GetParam() == PngEncoding::kPaethRuns ? qs::assets::PngEffort::Fast : qs::assets::PngEffort::Small;
  EXPECT_LT(png.size(), qs::assets::encode_png(frame, spng).size());
}

INSTANTIATE_TEST_SUITE_P(Encoding, PngEncode,
                         ::testing::Values(PngEncoding::kPaethRuns, PngEncoding::kBestFilterLevel6));

// A sequence through one PngScratch, as the capture's worker encodes it: kPaethRuns re-encodes only the
// rows that changed since the last kPaethRuns frame. Each file must decode to its own pixels and be the very
// file a fresh encoder writes, whatever came before: rows changed at the top, in the middle, at the bottom,
// none; a new size; alpha appearing and going; a kBestFilterLevel6 frame in between.
TEST(PngEncodeSequence, EachFrameIsTheFileAFreshEncoderWrites) {
  const auto change_rows = [](Image img, std::uint32_t y0, std::uint32_t y1, std::uint8_t v) {
    for (std::uint32_t y = y0; y < y1; ++y)
      for (std::uint32_t x = 3; x < img.width; x += 5) img.rgba[(std::size_t(y) * img.width + x) * 4 + 1] = v;
    return img;
  };
  const Image a = test_image(53, 40, true, 3);
  struct Step {
    Image image;
    PngEncoding encoding;
    const char* what;
  };
  Image translucent = a;
  translucent.rgba[(20 * 53 + 7) * 4 + 3] = 128;
  const std::vector<Step> steps = {
      {a, PngEncoding::kPaethRuns, "first frame"},
      {change_rows(a, 0, 1, 1), PngEncoding::kPaethRuns, "top row changed"},
      {change_rows(a, 17, 22, 2), PngEncoding::kPaethRuns, "middle rows changed"},
      {change_rows(a, 39, 40, 3), PngEncoding::kPaethRuns, "bottom row changed"},
      {change_rows(a, 39, 40, 3), PngEncoding::kPaethRuns, "nothing changed"},
      {a, PngEncoding::kPaethRuns, "back to the first"},
      {test_image(53, 41, true, 3), PngEncoding::kPaethRuns, "one row taller"},
      {test_image(52, 41, true, 3), PngEncoding::kPaethRuns, "one pixel narrower"},
      {translucent, PngEncoding::kPaethRuns, "alpha appears"},
      {a, PngEncoding::kPaethRuns, "alpha gone"},
      {change_rows(a, 5, 6, 9), PngEncoding::kBestFilterLevel6, "a kBestFilterLevel6 frame"},
      {change_rows(a, 5, 6, 9), PngEncoding::kPaethRuns, "kPaethRuns after kBestFilterLevel6"},
  };
  qs::media::PngScratch scratch;
  for (const Step& step : steps) {
    const std::vector<std::uint8_t> png = qs::media::encode_frame_png(step.image, step.encoding, scratch);
    EXPECT_TRUE(png == qs::media::encode_frame_png(step.image, step.encoding)) << step.what;
    const Image back = decode(png, "sequence");
    EXPECT_EQ(back.width, step.image.width) << step.what;
    EXPECT_TRUE(back.rgba == step.image.rgba) << step.what << ": decoded pixels differ";
  }
}

TEST(PngEncodeErrors, MismatchedBufferAndUnwritablePathAreReported) {
  Image bad{4, 4, std::vector<std::uint8_t>(15)};
  EXPECT_THROW(qs::media::encode_frame_png(bad), std::invalid_argument);
  EXPECT_THROW(qs::media::encode_frame_png(Image{}), std::invalid_argument);
  const std::filesystem::path path = "/nonexistent-dir/qs/frame.png";
  try {
    qs::media::save_frame_png(path, test_image(2, 2, true, 1));
    ADD_FAILURE() << "no error for an unwritable path";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
  }
}

}  // namespace
