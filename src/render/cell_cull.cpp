// The compare grid's conservative triangle cull (see cell_cull.h).
#include "render/cell_cull.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>

#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace qs::render {

namespace {

// Beyond this many pixels from the viewport a vertex is kept whatever its triangles (no int overflow;
// a triangle entirely that far out covers no pixel of any viewport either way).
constexpr float kFar = 1.0e7f;
// A gap code (below) names pixel centres K in [-kGapRange, kGapRange); a vertex beyond is never "in a
// gap", so that two different gaps never share a code.
constexpr std::int32_t kGapRange = 1 << 14;
constexpr std::uint32_t kNoGap = 0x8000u;          // one axis's code: a centre within the margin
constexpr std::uint32_t kNoGapBoth = 0x80008000u;  // both axes' kNoGap flags in a packed code

// floor and ceil for |x| < kFar (exact: such floats and their integer parts are exact in float), without
// the libm call that baseline x86-64 (no SSE4.1 rounding) makes of std::floor.
inline std::int32_t floor_int(float x) {
  const auto i = static_cast<std::int32_t>(x);
  return i - static_cast<std::int32_t>(x < static_cast<float>(i));
}
inline std::int32_t ceil_int(float x) {
  const auto i = static_cast<std::int32_t>(x);
  return i + static_cast<std::int32_t>(x > static_cast<float>(i));
}

// One axis of a vertex at framebuffer coordinate v. The pixel centres i + 0.5 within the margin of v are
// those with ceil(v - m - 0.5) = lo <= i <= hi = floor(v + m - 0.5): one (lo = hi) or none (hi = lo - 1,
// v lies in the gap between centres lo - 1 and lo). A triangle's box grown by the margin holds no centre
// on this axis exactly when max(hi) < min(lo) over its vertices, which (as hi >= lo - 1 for each) is
// when all three lie in the same gap. The code: lo + kGapRange for a vertex in a gap, else kNoGap.
inline std::uint32_t gap_code(float v) {
  const std::int32_t lo = ceil_int(v - kCullMargin - 0.5f), hi = floor_int(v + kCullMargin - 0.5f);
  // Without a branch (a vertex is in a gap about as often as not): a mask of all ones for a gap.
  const bool gap = (hi < lo) & (lo >= -kGapRange) & (lo < kGapRange);
  const std::uint32_t mask = 0u - static_cast<std::uint32_t>(gap);
  return (static_cast<std::uint32_t>(lo + kGapRange) & mask) | (kNoGap & ~mask);
}

// Vertex i's screen position and gap codes (project below), one vertex at a time.
void project_one(const glm::vec3& p, const glm::mat4& clip_from_object, const CullViewport& v, glm::vec2& xy,
                 std::uint32_t& gaps) {
  const float hw = 0.5f * v.width, hh = 0.5f * v.height;
  const glm::vec4 c = clip_from_object * glm::vec4(p, 1.0f);
  const float x = (c.x / c.w + 1.0f) * hw, y = (c.y / c.w + 1.0f) * hh;
  // On or behind the eye, not finite, or absurdly far out: always kept.
  const bool ok = c.w > 1e-6f && std::abs(x) < kFar && std::abs(y) < kFar;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  xy = ok ? glm::vec2(x, y) : glm::vec2(nan, nan);
  gaps = ok && v.single_sample ? gap_code(x) << 16 | gap_code(y) : kNoGapBoth;
}

#if defined(__SSE2__)
// project_one for four vertices at once, the same float operations in the same order (glm's mat4 x
// vec4 is (m0·x + m1·y) + (m2·z + m3), and SSE2's division and truncation are the scalar ones), so
// the same results bit for bit; the bench (bench/cull_bench.cpp) checks it against the scalar cull.
struct Project4 {
  __m128 m[4][4];  // clip_from_object[col][row], each broadcast
  __m128 hw, hh;
  __m128i single;  // all ones when single-sampled

  __m128 row(int r, __m128 x, __m128 y, __m128 z) const {
    return _mm_add_ps(_mm_add_ps(_mm_mul_ps(m[0][r], x), _mm_mul_ps(m[1][r], y)),
                      _mm_add_ps(_mm_mul_ps(m[2][r], z), m[3][r]));
  }
  // gap_code of four coordinates, kNoGap where `ok` is clear.
  static __m128i gap_codes(__m128 v, __m128i ok) {
    const __m128 a = _mm_sub_ps(_mm_sub_ps(v, _mm_set1_ps(kCullMargin)), _mm_set1_ps(0.5f));
    const __m128 b = _mm_sub_ps(_mm_add_ps(v, _mm_set1_ps(kCullMargin)), _mm_set1_ps(0.5f));
    const __m128i ta = _mm_cvttps_epi32(a), tb = _mm_cvttps_epi32(b);
    // ceil: +1 where the truncation is below; floor: -1 where it is above (the masks are -1).
    const __m128i lo = _mm_sub_epi32(ta, _mm_castps_si128(_mm_cmpgt_ps(a, _mm_cvtepi32_ps(ta))));
    const __m128i hi = _mm_add_epi32(tb, _mm_castps_si128(_mm_cmplt_ps(b, _mm_cvtepi32_ps(tb))));
    const __m128i gap = _mm_and_si128(_mm_and_si128(ok, _mm_cmplt_epi32(hi, lo)),
                                      _mm_and_si128(_mm_cmpgt_epi32(lo, _mm_set1_epi32(-kGapRange - 1)),
                                                    _mm_cmplt_epi32(lo, _mm_set1_epi32(kGapRange))));
    return _mm_or_si128(_mm_and_si128(_mm_add_epi32(lo, _mm_set1_epi32(kGapRange)), gap),
                        _mm_andnot_si128(gap, _mm_set1_epi32(std::int32_t(kNoGap))));
  }
  void operator()(const glm::vec3* p, glm::vec2* xy, std::uint32_t* gaps) const {
    const __m128 px = _mm_setr_ps(p[0].x, p[1].x, p[2].x, p[3].x);
    const __m128 py = _mm_setr_ps(p[0].y, p[1].y, p[2].y, p[3].y);
    const __m128 pz = _mm_setr_ps(p[0].z, p[1].z, p[2].z, p[3].z);
    const __m128 w = row(3, px, py, pz), one = _mm_set1_ps(1.0f);
    const __m128 x = _mm_mul_ps(_mm_add_ps(_mm_div_ps(row(0, px, py, pz), w), one), hw);
    const __m128 y = _mm_mul_ps(_mm_add_ps(_mm_div_ps(row(1, px, py, pz), w), one), hh);
    const __m128 abs_mask = _mm_castsi128_ps(_mm_set1_epi32(0x7fffffff)), far = _mm_set1_ps(kFar);
    const __m128 okf = _mm_and_ps(
        _mm_cmpgt_ps(w, _mm_set1_ps(1e-6f)),
        _mm_and_ps(_mm_cmplt_ps(_mm_and_ps(x, abs_mask), far), _mm_cmplt_ps(_mm_and_ps(y, abs_mask), far)));
    const __m128 nan = _mm_set1_ps(std::numeric_limits<float>::quiet_NaN());
    const __m128 xs = _mm_or_ps(_mm_and_ps(okf, x), _mm_andnot_ps(okf, nan));
    const __m128 ys = _mm_or_ps(_mm_and_ps(okf, y), _mm_andnot_ps(okf, nan));
    _mm_storeu_ps(&xy[0].x, _mm_unpacklo_ps(xs, ys));
    _mm_storeu_ps(&xy[2].x, _mm_unpackhi_ps(xs, ys));
    // The codes of a vertex that is not ok come from 0, not from its coordinates (no overflow).
    const __m128i ok = _mm_and_si128(_mm_castps_si128(okf), single);
    const __m128 zero = _mm_setzero_ps();
    const __m128i gx = gap_codes(_mm_or_ps(_mm_and_ps(okf, x), _mm_andnot_ps(okf, zero)), ok);
    const __m128i gy = gap_codes(_mm_or_ps(_mm_and_ps(okf, y), _mm_andnot_ps(okf, zero)), ok);
    _mm_storeu_si128(reinterpret_cast<__m128i*>(gaps), _mm_or_si128(_mm_slli_epi32(gx, 16), gy));
  }
};
#endif

// Fills s.xy (framebuffer pixels relative to the viewport's corner; NaN for a vertex on or behind the
// eye, so that every facing test on its triangles is false) and s.gaps (x code << 16 | y code).
void project(std::span<const glm::vec3> positions, const glm::mat4& clip_from_object, const CullViewport& v,
             CullScratch& s) {
  const std::size_t n = positions.size();
  s.xy.resize(n);
  s.gaps.resize(n);
  std::size_t i = 0;
#if defined(__SSE2__)
  Project4 four{};
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) four.m[c][r] = _mm_set1_ps(clip_from_object[c][r]);
  four.hw = _mm_set1_ps(0.5f * v.width);
  four.hh = _mm_set1_ps(0.5f * v.height);
  four.single = _mm_set1_epi32(v.single_sample ? -1 : 0);
  for (; i + 4 <= n; i += 4) four(&positions[i], &s.xy[i], &s.gaps[i]);
#endif
  for (; i < n; ++i) project_one(positions[i], clip_from_object, v, s.xy[i], s.gaps[i]);
}

// Faces away from the viewer by more than the margin can explain (vertices in pixels); false for NaN.
// `away` is -1 for VK_FRONT_FACE_CLOCKWISE, +1 for counter-clockwise: y points down in framebuffer
// coordinates, so a triangle that turns clockwise on screen has cross > 0.
bool faces_away(glm::vec2 a, glm::vec2 b, glm::vec2 c, float away) {
  const float e1x = b.x - a.x, e1y = b.y - a.y, e2x = c.x - a.x, e2y = c.y - a.y;
  const float cross = e1x * e2y - e2x * e1y;
  const float m = 2.0f * kCullMargin;  // per edge component
  const float tol = m * (std::abs(e1x) + std::abs(e1y) + std::abs(e2x) + std::abs(e2y)) + 2.0f * m * m;
  return away * cross > tol;
}

// All three vertices in the same gap on one axis (gap_code): the grown box holds no pixel centre.
bool misses_centres(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  const std::uint32_t d = (a ^ b) | (b ^ c) | (a & kNoGapBoth);
  return (static_cast<int>((d >> 16) == 0) | static_cast<int>((d & 0xFFFFu) == 0)) != 0;
}

// At most this many pixel centres in a triangle's grown box are tested one by one (below); a larger
// triangle is kept untested (it covers a centre all but always).
constexpr int kMaxCentres = 16;

// Whether the triangle (framebuffer pixels, all finite) may cover one of the pixel centres in its box
// grown by the margin: when there are at most kMaxCentres, each centre p is tested by the three edge
// functions, each within the margin's effect of the sign a covered centre has (either winding; ties
// count as covered), else true. With each device vertex within m of ours per axis, an edge u -> v's
// function at p, (v - u) x (p - u), moves by at most m(|dx| + |dy|) + 2m(|rx| + |ry|) + 4m^2 (d = v - u,
// r = p - u). Float is enough: the differences of nearby coordinates are exact (Sterbenz), and the
// products' rounding (kRounding) is far below the margin's effect.
bool may_cover_a_centre(glm::vec2 a, glm::vec2 b, glm::vec2 c) {
  constexpr float m = kCullMargin, kRounding = 1e-4f;
  const int x0 = ceil_int(std::min({a.x, b.x, c.x}) - m - 0.5f),
            x1 = floor_int(std::max({a.x, b.x, c.x}) + m - 0.5f);
  const int y0 = ceil_int(std::min({a.y, b.y, c.y}) - m - 0.5f),
            y1 = floor_int(std::max({a.y, b.y, c.y}) + m - 0.5f);
  const int w = x1 - x0 + 1, h = y1 - y0 + 1;  // each below 2 kFar + 2: no overflow
  if (w > kMaxCentres || h > kMaxCentres || w * h > kMaxCentres) return true;
  const glm::vec2 v[3] = {a, b, c};
  glm::vec2 d[3];
  float tol_d[3];
  for (int k = 0; k < 3; ++k) {
    d[k] = v[(k + 1) % 3] - v[k];
    tol_d[k] = m * (std::abs(d[k].x) + std::abs(d[k].y)) + 4.0f * m * m + kRounding;
  }
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      const glm::vec2 p(float(x) + 0.5f, float(y) + 0.5f);
      bool above = true, below = true;
      for (int k = 0; k < 3; ++k) {
        const glm::vec2 r = p - v[k];
        const float e = d[k].x * r.y - d[k].y * r.x;
        const float tol = tol_d[k] + 2.0f * m * (std::abs(r.x) + std::abs(r.y));
        above &= e >= -tol;
        below &= e <= tol;
      }
      if (above || below) return true;
    }
  return false;
}

// The second pass (single-sampled only): of the triangles the first kept, those whose box holds a
// centre, drops the ones that cover none of them; most of the skull's triangles in a cell are smaller
// than a pixel, and two thirds of the first pass's are of this kind. Keeps their order.
void drop_uncovering(std::vector<std::uint32_t>& out, std::size_t start, std::span<const glm::vec2> xy) {
  std::uint32_t* end = out.data() + start;
  for (std::size_t t = start; t + 2 < out.size(); t += 3) {
    const std::uint32_t ia = out[t], ib = out[t + 1], ic = out[t + 2];
    bool keep = true;
    if (ia < xy.size() && ib < xy.size() && ic < xy.size()) {
      const glm::vec2 a = xy[ia], b = xy[ib], c = xy[ic];
      // A NaN vertex (on or behind the eye) fails every comparison: such a triangle stays.
      const bool finite = a.x == a.x && b.x == b.x && c.x == c.x;
      keep = !finite || may_cover_a_centre(a, b, c);
    }
    end[0] = ia;
    end[1] = ib;
    end[2] = ic;
    end += keep ? 3 : 0;
  }
  out.resize(static_cast<std::size_t>(end - out.data()));
}

}  // namespace

void cull_triangles(std::span<const glm::vec3> positions, std::span<const std::uint32_t> indices,
                    const glm::mat4& clip_from_object, const CullViewport& viewport,
                    std::vector<std::uint32_t>& out, CullScratch& scratch) {
  project(positions, clip_from_object, viewport, scratch);
  const std::uint32_t* gaps = scratch.gaps.data();
  const glm::vec2* xy = scratch.xy.data();
  const std::size_t n = positions.size();
  const std::size_t start = out.size();
  if (n == 0) {  // nothing to judge: every triangle drawn as given
    out.insert(out.end(), indices.begin(), indices.begin() + std::ptrdiff_t(indices.size() / 3 * 3));
    return;
  }
  const auto last = static_cast<std::uint32_t>(std::min<std::size_t>(n - 1, UINT32_MAX));
  const float away = viewport.front_clockwise ? -1.0f : 1.0f;
  // No branch in the loop (whether a triangle is kept is data, and mispredicted often): every triangle
  // is tested and written, and the end advanced only past the kept ones.
  out.resize(start + indices.size() / 3 * 3);
  std::uint32_t* end = out.data() + start;
  for (std::size_t t = 0; t + 2 < indices.size(); t += 3) {
    const std::uint32_t ia = indices[t], ib = indices[t + 1], ic = indices[t + 2];
    // A triangle with an index out of range is drawn as given (the tests read a valid vertex instead).
    const bool valid = (ia < n) & (ib < n) & (ic < n);
    const std::uint32_t a = std::min(ia, last), b = std::min(ib, last), c = std::min(ic, last);
    const int misses = static_cast<int>(misses_centres(gaps[a], gaps[b], gaps[c]));  // (both, no branch)
    const int faces = static_cast<int>(faces_away(xy[a], xy[b], xy[c], away));
    const bool drop = (static_cast<int>(valid) & (misses | faces)) != 0;
    end[0] = ia;
    end[1] = ib;
    end[2] = ic;
    end += drop ? 0 : 3;
  }
  out.resize(static_cast<std::size_t>(end - out.data()));
  if (viewport.single_sample) drop_uncovering(out, start, scratch.xy);
}

void cull_triangles(std::span<const glm::vec3> positions, std::span<const std::uint32_t> indices,
                    const glm::mat4& clip_from_object, const CullViewport& viewport,
                    std::vector<std::uint32_t>& out) {
  CullScratch scratch;
  cull_triangles(positions, indices, clip_from_object, viewport, out, scratch);
}

}  // namespace qs::render
