// Shared by the fuzz targets: the input as text, and a check that traps, so that libFuzzer records a
// broken property as a crash.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>

namespace qs::fuzz {

inline std::string_view bytes(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

inline void require(bool ok) {
  if (!ok) __builtin_trap();
}

}  // namespace qs::fuzz
