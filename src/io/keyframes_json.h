// The keyframes JSON format (version 1), documented in docs/keyframes-format.md. This is the only code
// that reads or writes it. Loading never throws for bad input: it returns every problem it found.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "anim/clip.h"
#include "io/diagnostic.h"

namespace qs::io {

inline constexpr int kKeyframesFormatVersion = 1;
inline constexpr std::uintmax_t kMaxKeyframesFileBytes = 64u << 20;  // 64 MiB
inline constexpr std::size_t kMaxErrors = 50;  // after this many errors the validator stops
// After this many warnings the rest are only counted (one summary warning at the end): a warning per
// key would otherwise cost more memory than the key's text (issue 11: at most 8x the file size).
inline constexpr std::size_t kMaxWarnings = 50;

struct LoadResult {
  std::optional<anim::Clip> clip;       // set exactly when there are no errors (warnings are fine)
  std::vector<Diagnostic> diagnostics;  // errors and warnings, in the order they were found
  bool ok() const { return clip.has_value(); }
};

// Reads and validates a file. `path` is used as given in the diagnostics.
LoadResult load_keyframes(const std::filesystem::path& path);
// Validates text; `file_name` only labels the diagnostics.
LoadResult parse_keyframes(std::string_view text, std::string file_name);

// The clip as version-1 JSON: rotations as {"quaternion": [x, y, z, w]}, every number with %.9g so
// that loading it back gives bit-identical floats. Throws std::invalid_argument for a clip without a
// keyframe view (tracks with different times or cubic segments, see anim::Clip::keys).
std::string to_json(const anim::Clip& clip);
// Writes to_json(clip) atomically: a temporary file in the same directory, then rename(). On failure
// the original file is untouched and std::runtime_error("PATH: what failed") is thrown.
void save_keyframes(const std::filesystem::path& path, const anim::Clip& clip);

}  // namespace qs::io
