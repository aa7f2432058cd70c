// Keyframes files as text, shared by the tests that write them to disk and watch them change.
#pragma once

namespace qs::test {

// Two keys, no loop: a translation from (1, 2, 3) to (3, 2, 1) over one second, no rotation.
inline constexpr const char* kTwoKeysJson = R"({"version": 1, "loop": false, "keyframes": [
  {"time": 0, "translation": [1, 2, 3], "scale": 1, "rotation": {"axis": [0, 1, 0], "degrees": 0}},
  {"time": 1, "translation": [3, 2, 1], "scale": 1, "rotation": {"axis": [0, 1, 0], "degrees": 0}}]}
)";

}  // namespace qs::test
