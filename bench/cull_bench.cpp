// The compare grid's per-cell triangle cull (render/cell_cull.h) on the shipped skull, as the renderer
// runs it for `render --compare` with six methods at 800x600: each cell's clip_from_object from the
// scene's camera, the cell's aspect and the skull clip's world matrix at frames spread over the loop.
// Reports CPU time per cell and, as counters, ns per triangle and the fraction of triangles kept. The
// baseline in the same run: the cull as it was before (commit 3e04ff9, margin 1/32, copied below);
// before timing, the bench checks that the cull keeps a subsequence of the baseline's triangles at
// every sampled frame.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <vector>

#include <glm/vec4.hpp>

#include "anim/clip.h"
#include "app/core/cli_options.h"
#include "app/core/scene_assets.h"
#include "render/cell_cull.h"
#include "render/compare_grid.h"

namespace {

// ---- the baseline: render/cell_cull.cpp at 3e04ff9, with its margin ----
constexpr float kBeforeMargin = 1.0f / 32.0f;

// Beyond this many pixels from the viewport a vertex's pixel-centre range is clamped (no int overflow;
// a triangle entirely that far out covers no pixel of any viewport either way).
constexpr float kFar = 1.0e7f;

struct ScreenVertex {
  // Framebuffer pixels relative to the viewport's corner; NaN for a vertex on or behind the eye, so
  // that every test on its triangles is false and they are kept.
  float x = 0.0f, y = 0.0f;
  // The pixel centres (i + 0.5) a triangle through this vertex could reach on each axis start at
  // `lo` or later and end at `hi` or earlier (the margin included): for a triangle, the first centre
  // in its box is the smallest lo and the last the largest hi of its three vertices.
  std::int32_t x_lo = 0, x_hi = 0, y_lo = 0, y_hi = 0;
};

// floor and ceil for |x| < kFar (exact: such floats and their integer parts are exact in float), without
// the libm call that baseline x86-64 (no SSE4.1 rounding) makes of std::floor.
std::int32_t floor_int(float x) {
  const auto i = static_cast<std::int32_t>(x);
  return i - static_cast<std::int32_t>(x < static_cast<float>(i));
}
std::int32_t ceil_int(float x) {
  const auto i = static_cast<std::int32_t>(x);
  return i + static_cast<std::int32_t>(x > static_cast<float>(i));
}

ScreenVertex project(const glm::mat4& clip_from_object, const glm::vec3& p, float hw, float hh) {
  const glm::vec4 c = clip_from_object * glm::vec4(p, 1.0f);
  const float x = (c.x / c.w + 1.0f) * hw, y = (c.y / c.w + 1.0f) * hh;
  // On or behind the eye, not finite, or absurdly far out (no int overflow below): always kept.
  if (!(c.w > 1e-6f && std::abs(x) < kFar && std::abs(y) < kFar)) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    constexpr std::int32_t lo = std::numeric_limits<std::int32_t>::min();
    constexpr std::int32_t hi = std::numeric_limits<std::int32_t>::max();
    return {nan, nan, lo, hi, lo, hi};
  }
  return {x,
          y,
          ceil_int(x - kBeforeMargin - 0.5f),
          floor_int(x + kBeforeMargin - 0.5f),
          ceil_int(y - kBeforeMargin - 0.5f),
          floor_int(y + kBeforeMargin - 0.5f)};
}

// Faces away from the viewer by more than the margin can explain (vertices in pixels); false for NaN.
bool faces_away(const ScreenVertex& a, const ScreenVertex& b, const ScreenVertex& c, bool front_clockwise) {
  const float e1x = b.x - a.x, e1y = b.y - a.y, e2x = c.x - a.x, e2y = c.y - a.y;
  // y points down in framebuffer coordinates: a triangle that turns clockwise on screen has cross > 0.
  const float cross = e1x * e2y - e2x * e1y;
  const float m = 2.0f * kBeforeMargin;  // per edge component
  const float tol = m * (std::abs(e1x) + std::abs(e1y) + std::abs(e2x) + std::abs(e2y)) + 2.0f * m * m;
  return front_clockwise ? cross < -tol : cross > tol;
}

// No pixel centre on one of the axes lies in the triangle's box grown by the margin.
bool misses_centres(const ScreenVertex& a, const ScreenVertex& b, const ScreenVertex& c) {
  // Both axes always (no || ): they are cheap, and a branch on them would be mispredicted often.
  const bool x = std::max(std::max(a.x_hi, b.x_hi), c.x_hi) < std::min(std::min(a.x_lo, b.x_lo), c.x_lo);
  const bool y = std::max(std::max(a.y_hi, b.y_hi), c.y_hi) < std::min(std::min(a.y_lo, b.y_lo), c.y_lo);
  return (static_cast<int>(x) | static_cast<int>(y)) != 0;
}

void cull_triangles_before(std::span<const glm::vec3> positions, std::span<const std::uint32_t> indices,
                           const glm::mat4& clip_from_object, const qs::render::CullViewport& viewport,
                           std::vector<std::uint32_t>& out) {
  std::vector<ScreenVertex> screen(positions.size());
  const float hw = 0.5f * viewport.width, hh = 0.5f * viewport.height;
  for (std::size_t i = 0; i < positions.size(); ++i)
    screen[i] = project(clip_from_object, positions[i], hw, hh);
  // Every triangle is written and the end advanced only past the kept ones (no branch on the write).
  const std::size_t start = out.size();
  out.resize(start + indices.size() / 3 * 3);
  std::uint32_t* end = out.data() + start;
  for (std::size_t t = 0; t + 2 < indices.size(); t += 3) {
    const std::uint32_t ia = indices[t], ib = indices[t + 1], ic = indices[t + 2];
    bool drop = false;
    if (ia < screen.size() && ib < screen.size() && ic < screen.size()) {  // else: drawn as given
      const ScreenVertex &a = screen[ia], &b = screen[ib], &c = screen[ic];
      drop = (viewport.single_sample && misses_centres(a, b, c)) ||
             faces_away(a, b, c, viewport.front_clockwise);
    }
    end[0] = ia;
    end[1] = ib;
    end[2] = ic;
    end += drop ? 0 : 3;
  }
  out.resize(static_cast<std::size_t>(end - out.data()));
}

// ---- end of the baseline ----

struct CullCase {
  qs::render::Scene scene;
  std::vector<glm::mat4> clip_from_object;  // one per sampled frame
  qs::render::CullViewport viewport;
};

const CullCase& skull_case() {
  static const CullCase c = [] {
    qs::app::SceneCliOptions o;
    o.model = QS_SKULL_GLB;
    o.keyframes = QS_SKULL_JSON;
    qs::app::SceneAssets a = qs::app::load_scene_assets(o);
    CullCase r;
    const qs::render::GridLayout grid = qs::render::grid_layout(800, 600, 6);
    const qs::render::CellRect cell = grid.cells.front();
    r.viewport = {.width = float(cell.width), .height = float(cell.height)};
    const glm::mat4 view_proj =
        qs::render::projection_matrix(a.scene.camera, float(cell.width) / float(cell.height)) *
        qs::render::view_matrix(a.scene.camera);
    const float duration = a.clip.duration();
    for (const qs::render::RenderItem& it : a.scene.items) {
      if (!it.animated) continue;
      for (int i = 0; i < 24; ++i)
        r.clip_from_object.push_back(
            view_proj *
            qs::anim::world_matrix(a.clip.sample(a.clip.start_time() + duration * float(i) / 24.0f)) *
            it.world);
      r.scene.meshes.push_back(a.scene.meshes[it.mesh]);
      break;
    }
    return r;
  }();
  return c;
}

// At every sampled frame, the cull keeps a subsequence of the baseline's triangles (it drops more, by
// its centre-by-centre pass, and keeps the order), or the bench stops (exit 1).
void check_subset(const CullCase& c) {
  const qs::assets::Mesh& m = c.scene.meshes.front();
  std::vector<std::uint32_t> a, b;
  for (const glm::mat4& mvp : c.clip_from_object) {
    a.clear();
    b.clear();
    cull_triangles_before(m.positions, m.indices, mvp, c.viewport, a);
    qs::render::cull_triangles(m.positions, m.indices, mvp, c.viewport, b);
    std::size_t j = 0;
    for (std::size_t i = 0; i + 2 < a.size() && j + 2 < b.size(); i += 3)
      if (a[i] == b[j] && a[i + 1] == b[j + 1] && a[i + 2] == b[j + 2]) j += 3;
    if (j != b.size()) {
      std::fprintf(stderr, "cull_bench: the cull keeps a triangle the baseline drops (or reorders)\n");
      std::exit(1);
    }
  }
}

// One cell per iteration, cycling through the sampled frames; `cull` is the baseline or the product's.
template <typename Cull>
void run_cells(benchmark::State& state, Cull cull) {
  const CullCase& c = skull_case();
  check_subset(c);
  const qs::assets::Mesh& m = c.scene.meshes.front();
  std::vector<std::uint32_t> out;
  out.reserve(m.indices.size());
  std::size_t i = 0, kept = 0, cells = 0;
  for (auto _ : state) {
    out.clear();
    cull(m, c.clip_from_object[i], c.viewport, out);
    benchmark::DoNotOptimize(out.data());
    kept += out.size();
    ++cells;
    i = (i + 1) % c.clip_from_object.size();
  }
  const std::size_t triangle_count = m.indices.size() / 3;
  const auto triangles = double(triangle_count);
  state.counters["ns_per_triangle"] = benchmark::Counter(
      double(cells) * triangles * 1e-9, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["kept"] = double(kept) / double(cells) / double(m.indices.size());
  state.counters["triangles"] = triangles;
  state.counters["vertices"] = double(m.positions.size());
}

void BM_CullCellBefore(benchmark::State& state) {
  run_cells(state, [](const qs::assets::Mesh& m, const glm::mat4& mvp, const qs::render::CullViewport& v,
                      std::vector<std::uint32_t>& out) {
    cull_triangles_before(m.positions, m.indices, mvp, v, out);
  });
}
BENCHMARK(BM_CullCellBefore)->Unit(benchmark::kMicrosecond);

// The renderer's call: its scratch kept from cell to cell.
void BM_CullCell(benchmark::State& state) {
  qs::render::CullScratch scratch;
  run_cells(state, [&scratch](const qs::assets::Mesh& m, const glm::mat4& mvp,
                              const qs::render::CullViewport& v, std::vector<std::uint32_t>& out) {
    qs::render::cull_triangles(m.positions, m.indices, mvp, v, out, scratch);
  });
}
BENCHMARK(BM_CullCell)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
