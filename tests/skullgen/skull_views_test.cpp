// The committed skull's proportions, measured the way issue 23 measured the book's skull: each view as
// tools/render-skull-views.sh renders it (`quatskull render` on lavapipe), the silhouette cropped to its
// bounding box, width : height in pixels. The silhouette is every pixel that differs from the same scene
// rendered without the skull (the script's empty.png: no shadows or mirrors, so nothing else changes).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "assets/image.h"
#include "support/files.h"

namespace {

namespace fs = std::filesystem;

struct Box {
  int x0 = 1 << 30, y0 = 1 << 30, x1 = -1, y1 = -1;  // inclusive pixel bounds; empty while x1 < x0
  bool empty() const { return x1 < x0; }
  double aspect() const { return double(x1 - x0 + 1) / double(y1 - y0 + 1); }
};

// Where `view` differs from `empty` by more than a rounding step in any channel.
Box silhouette(const qs::assets::Image& view, const qs::assets::Image& empty) {
  Box b;
  for (std::uint32_t y = 0; y < view.height; ++y)
    for (std::uint32_t x = 0; x < view.width; ++x) {
      const std::size_t i = (std::size_t(y) * view.width + x) * 4;
      bool differs = false;
      for (int c = 0; c < 3; ++c) differs |= std::abs(int(view.rgba[i + c]) - int(empty.rgba[i + c])) > 2;
      if (!differs) continue;
      b.x0 = std::min(b.x0, int(x));
      b.y0 = std::min(b.y0, int(y));
      b.x1 = std::max(b.x1, int(x));
      b.y1 = std::max(b.y1, int(y));
    }
  return b;
}

// The view's silhouette box, from the views in `dir`; fails the test if it is empty or touches the
// picture's edge (a cut-off silhouette has no meaningful proportions).
Box measure(const fs::path& dir, const std::string& view) {
  const qs::assets::Image img = qs::assets::load_png(dir / (view + ".png"));
  const qs::assets::Image empty = qs::assets::load_png(dir / "empty.png");
  EXPECT_EQ(img.width, empty.width);
  EXPECT_EQ(img.height, empty.height);
  const Box b = silhouette(img, empty);
  EXPECT_FALSE(b.empty()) << view << ": no skull in the picture";
  EXPECT_TRUE(b.x0 > 0 && b.y0 > 0 && b.x1 + 1 < int(img.width) && b.y1 + 1 < int(img.height))
      << view << ": the skull touches the edge of the picture";
  std::printf("%s: silhouette %d x %d px at (%d, %d), width : height %.3f\n", view.c_str(), b.x1 - b.x0 + 1,
              b.y1 - b.y0 + 1, b.x0, b.y0, b.aspect());
  return b;
}

// The book's skull (issue 23): front 0.86, side 1.31, top 0.74, to within 0.03. One test, so the views
// are rendered once (about ten seconds on lavapipe).
TEST(SkullViews, AreProportionedLikeTheBooksSkull) {
  const qs::test::ScratchDir dir("skull_views");
  const std::string cmd = std::string("QUATSKULL=\"") + QS_QUATSKULL_EXE + "\" bash \"" + QS_RENDER_VIEWS +
                          "\" \"" + QS_SKULL_GLB + "\" - \"" + dir.path().string() + "\" >/dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  EXPECT_NEAR(measure(dir.path(), "front").aspect(), 0.86, 0.03);
  EXPECT_NEAR(measure(dir.path(), "side").aspect(), 1.31, 0.03);
  EXPECT_NEAR(measure(dir.path(), "top").aspect(), 0.74, 0.03);
  measure(dir.path(), "threequarter");  // no target, but the whole skull must be in the picture
}

}  // namespace
