// The keyframes validator: any input gives diagnostics or a clip, and every clip it accepts samples to
// finite poses and world matrices at its keys, just beside them, between them and outside (issue 11).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "fuzz_util.h"
#include "io/keyframes_json.h"

namespace {

void check_pose(const qs::anim::Pose& p) {
  const glm::mat4 m = qs::anim::world_matrix(p);
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) qs::fuzz::require(std::isfinite(m[c][r]));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const qs::io::LoadResult r = qs::io::parse_keyframes(qs::fuzz::bytes(data, size), "fuzz.json");
  qs::fuzz::require(r.ok() || qs::io::has_errors(r.diagnostics));
  if (!r.clip) return 0;
  const qs::anim::Clip& clip = *r.clip;
  qs::anim::Sampler sampler(clip);
  const float inf = std::numeric_limits<float>::infinity();
  std::vector<float> times = {-1.0f, 0.0f, inf, -inf, std::numeric_limits<float>::quiet_NaN()};
  const auto keys = clip.times();
  for (std::size_t i = 0; i < keys.size() && i < 64; ++i) {
    times.insert(times.end(), {keys[i], std::nextafter(keys[i], -inf), std::nextafter(keys[i], inf)});
    if (i + 1 < keys.size()) times.push_back(keys[i] + 0.5f * (keys[i + 1] - keys[i]));
  }
  for (const float t : times) {
    check_pose(clip.sample(t));
    check_pose(sampler.sample(t));
  }
  return 0;
}
