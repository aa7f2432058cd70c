// Text stamped into CPU images (media/text_stamp.h): sizes, placement, clipping, scaling.
#include "media/text_stamp.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

namespace qs::media {
namespace {

struct Image {
  int width, height;
  std::vector<std::uint8_t> px;
  Image(int w, int h) : width(w), height(h), px(static_cast<std::size_t>(w) * h * 4, 0) {
    for (std::size_t i = 3; i < px.size(); i += 4) px[i] = 255;
  }
  RgbaView view() { return {px, width, height}; }
  std::uint8_t red(int x, int y) const { return px[(static_cast<std::size_t>(y) * width + x) * 4]; }
  int lit() const {
    int n = 0;
    for (std::size_t i = 0; i < px.size(); i += 4) n += px[i] != 0;
    return n;
  }
};

constexpr Rgba kWhite{255, 255, 255, 255};

TEST(TextStamp, SizesFollowTheFontAndScale) {
  // ProggyClean is a 13 px monospace font with a 7 px advance; descenders reach one row lower.
  EXPECT_GE(text_height(1), 13);
  EXPECT_LE(text_height(1), 15);
  EXPECT_EQ(text_height(3), 3 * text_height(1));
  EXPECT_EQ(text_width("t = 1.25 s", 1), 70);
  EXPECT_EQ(text_width("t = 1.25 s", 2), 140);
  EXPECT_EQ(text_width("", 4), 0);
}

TEST(TextStamp, InkStaysInsideTheTextBox) {
  Image img(64, 32);
  draw_text(img.view(), 10, 5, "Hq", 1, kWhite);
  EXPECT_GT(img.lit(), 10);
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x)
      if (img.red(x, y) != 0) {
        EXPECT_GE(x, 10);
        EXPECT_LT(x, 10 + text_width("Hq", 1));
        EXPECT_GE(y, 5);
        EXPECT_LT(y, 5 + text_height(1));
      }
  for (std::size_t i = 3; i < img.px.size(); i += 4) ASSERT_EQ(img.px[i], 255);  // alpha kept
}

TEST(TextStamp, LettersDiffer) {
  Image a(16, 16), b(16, 16);
  draw_text(a.view(), 0, 0, "I", 1, kWhite);
  draw_text(b.view(), 0, 0, "W", 1, kWhite);
  EXPECT_NE(a.px, b.px);
  EXPECT_LT(a.lit(), b.lit());  // an I has less ink than a W
}

TEST(TextStamp, ScaleIsNearestNeighbour) {
  Image one(32, 16), two(64, 32);
  draw_text(one.view(), 0, 0, "Ag", 1, kWhite);
  draw_text(two.view(), 0, 0, "Ag", 2, kWhite);
  for (int y = 0; y < two.height; ++y)
    for (int x = 0; x < two.width; ++x) ASSERT_EQ(two.red(x, y), one.red(x / 2, y / 2)) << x << "," << y;
}

TEST(TextStamp, ClipsAtEveryEdge) {
  Image img(12, 8);
  for (int x : {-20, -3, 0, 5, 11, 40})
    for (int y : {-20, -6, 0, 4, 7, 40}) draw_text(img.view(), x, y, "MW?~", 3, kWhite);
  Image far(12, 8);
  draw_text(far.view(), 100, 100, "far away", 1, kWhite);
  EXPECT_EQ(far.lit(), 0);
}

TEST(TextStamp, NonAsciiDrawsAsQuestionMark) {
  Image a(16, 16), b(16, 16);
  draw_text(a.view(), 0, 0, "\xc3", 1, kWhite);
  draw_text(b.view(), 0, 0, "?", 1, kWhite);
  EXPECT_EQ(a.px, b.px);
}

TEST(TextStamp, HalfOpaqueColourBlends) {
  Image img(16, 16);
  draw_text(img.view(), 0, 0, "#", 1, {255, 0, 0, 128});
  int brightest = 0;
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) brightest = std::max<int>(brightest, img.red(x, y));
  EXPECT_GE(brightest, 126);
  EXPECT_LE(brightest, 130);
}

TEST(TextStamp, FillRectClips) {
  Image img(8, 8);
  fill_rect(img.view(), -2, 6, 5, 10, kWhite);
  EXPECT_EQ(img.lit(), 3 * 2);
}

}  // namespace
}  // namespace qs::media
