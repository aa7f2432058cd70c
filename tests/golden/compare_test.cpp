// The golden comparison rule, on synthetic images: exact -> pass; every channel within 2 and at most
// 0.1% of pixels off by more than 1 -> pass; anything else -> fail.
#include <gtest/gtest.h>

#include "compare.h"

namespace {

using qs::assets::Image;
using qs::golden::compare;

Image grey(unsigned w, unsigned h, std::uint8_t v) {
  Image img{w, h, std::vector<std::uint8_t>(std::size_t(w) * h * 4, v)};
  for (std::size_t i = 3; i < img.rgba.size(); i += 4) img.rgba[i] = 255;
  return img;
}

// Adds `delta` to the green channel of the first `count` pixels.
Image perturb(Image img, std::size_t count, int delta) {
  for (std::size_t p = 0; p < count; ++p) img.rgba[p * 4 + 1] = std::uint8_t(img.rgba[p * 4 + 1] + delta);
  return img;
}

TEST(GoldenCompare, IdenticalIsExact) {
  const auto r = compare(grey(40, 30, 100), grey(40, 30, 100));
  EXPECT_TRUE(r.exact);
  EXPECT_TRUE(r.pass);
  EXPECT_EQ(r.expected_hash, r.actual_hash);
}

TEST(GoldenCompare, OneLsbEverywherePasses) {
  const Image e = grey(40, 30, 100);
  const auto r = compare(e, perturb(e, 40 * 30, 1));
  EXPECT_FALSE(r.exact);
  EXPECT_TRUE(r.pass);
  EXPECT_EQ(r.max_delta[1], 1);
  EXPECT_EQ(r.pixels_over_one, 0u);
}

TEST(GoldenCompare, TwoLsbWithinBudgetPasses) {
  const Image e = grey(400, 300, 100);  // 120000 px: the 0.1% budget is 120 px
  EXPECT_TRUE(compare(e, perturb(e, 120, 2)).pass);
  EXPECT_TRUE(compare(e, perturb(e, 120, -2)).pass);
}

TEST(GoldenCompare, TwoLsbOverBudgetFails) {
  const Image e = grey(400, 300, 100);
  const auto r = compare(e, perturb(e, 121, 2));
  EXPECT_FALSE(r.pass);
  EXPECT_EQ(r.pixels_over_one, 121u);
}

TEST(GoldenCompare, ThreeLsbAnywhereFails) {
  const Image e = grey(400, 300, 100);
  const auto r = compare(e, perturb(e, 1, 3));
  EXPECT_FALSE(r.pass);
  EXPECT_EQ(r.max_delta[1], 3);
}

TEST(GoldenCompare, SizeMismatchFails) {
  const auto r = compare(grey(40, 30, 100), grey(30, 40, 100));
  EXPECT_FALSE(r.same_size);
  EXPECT_FALSE(r.pass);
}

TEST(GoldenCompare, HashDependsOnSizeAndPixels) {
  EXPECT_NE(qs::golden::image_hash(grey(40, 30, 1)), qs::golden::image_hash(grey(30, 40, 1)));
  EXPECT_NE(qs::golden::image_hash(grey(40, 30, 1)), qs::golden::image_hash(grey(40, 30, 2)));
}

TEST(GoldenCompare, DiffMarksDifferingPixelsRed) {
  const Image e = grey(4, 4, 100);
  const Image d = qs::golden::diff_image(e, perturb(e, 1, 5));
  EXPECT_EQ(d.rgba[0], 255);
  EXPECT_EQ(d.rgba[1], 0);
  EXPECT_LT(d.rgba[4], 100);  // unchanged pixels are darkened grey
}

}  // namespace
