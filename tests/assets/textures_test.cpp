// The committed textures must be exactly what tools/texgen produces now, and must tile.
#include <gtest/gtest.h>

#include <array>
#include <cstdlib>
#include <string>
#include <vector>

#include "assets/image.h"
#include "support/files.h"
#include "textures.h"

namespace qs::texgen {
namespace {

const std::filesystem::path kDir = std::filesystem::path(QS_SOURCE_DIR) / "assets/textures";

// Mean absolute RGB difference between column (or row) a and b.
double line_diff(const qs::assets::Image& img, std::uint32_t a, std::uint32_t b, bool columns) {
  double sum = 0;
  for (std::uint32_t i = 0; i < img.width; ++i) {
    const std::size_t pa = columns ? (std::size_t(i) * img.width + a) : (std::size_t(a) * img.width + i);
    const std::size_t pb = columns ? (std::size_t(i) * img.width + b) : (std::size_t(b) * img.width + i);
    for (int c = 0; c < 3; ++c) sum += std::abs(int(img.rgba[pa * 4 + c]) - int(img.rgba[pb * 4 + c]));
  }
  return sum / (3.0 * img.width);
}

TEST(Textures, CommittedPngsMatchFreshOutput) {
  for (const Texture& t : all_textures()) {
    const qs::assets::Image fresh = t.make();
    ASSERT_EQ(fresh.width, 512u);
    ASSERT_EQ(fresh.height, 512u);
    const std::vector<std::uint8_t> png = qs::assets::encode_png(fresh);
    EXPECT_TRUE(std::string(png.begin(), png.end()) == qs::test::read_file(kDir / t.file))
        << t.file << " differs from texgen output: run the regen_textures target and commit";
  }
}

TEST(Textures, WrapSeamlessly) {
  for (const Texture& t : all_textures()) {
    const qs::assets::Image img = qs::assets::load_png(kDir / t.file);
    ASSERT_EQ(img.width, img.height);
    const std::uint32_t n = img.width;
    for (bool columns : {true, false}) {
      double interior = 0, worst = 0;
      for (std::uint32_t i = 0; i + 1 < n; ++i) {
        const double d = line_diff(img, i, i + 1, columns);
        interior += d;
        worst = std::max(worst, d);
      }
      interior /= double(n - 1);
      const double seam = line_diff(img, n - 1, 0, columns);
      // The seam is just another pair of neighbouring lines: no worse than a typical interior pair.
      EXPECT_LE(seam, 1.5 * interior + 1.0) << t.file << (columns ? " left/right" : " top/bottom") << " seam "
                                            << seam << " interior mean " << interior;
      // And the textures are not flat: neighbouring lines do differ somewhere.
      EXPECT_GT(worst, 1.0) << t.file;
    }
  }
}

TEST(Textures, LookLikeTheirMaterial) {
  // Average colours: bricks clearly red, stone and tiles nearly grey, tiles lighter than stone.
  auto mean = [](const qs::assets::Image& img) {
    double s[3] = {0, 0, 0};
    for (std::size_t i = 0; i < img.rgba.size(); i += 4)
      for (int c = 0; c < 3; ++c) s[c] += img.rgba[i + c];
    const double n = double(img.rgba.size() / 4);
    return std::array<double, 3>{s[0] / n, s[1] / n, s[2] / n};
  };
  const auto b = mean(qs::assets::load_png(kDir / "bricks.png"));
  const auto s = mean(qs::assets::load_png(kDir / "stone.png"));
  const auto t = mean(qs::assets::load_png(kDir / "tile.png"));
  EXPECT_GT(b[0], 1.4 * b[1]);
  EXPECT_LT(std::abs(s[0] - s[2]), 12.0);
  EXPECT_LT(std::abs(t[0] - t[2]), 20.0);
  EXPECT_GT(t[1], s[1]);
}

}  // namespace
}  // namespace qs::texgen
