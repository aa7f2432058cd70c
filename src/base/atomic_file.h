// Writing a file so that readers see the old contents or the new, never half a file, and a failed
// write leaves the old file untouched: write a hidden temporary next to the target, then rename().
#pragma once

#include <filesystem>
#include <string_view>

namespace qs::base {

enum class Sync {
  Durable,  // fsync before the rename: the user's own documents (keyframes, meshes)
  Fast,     // no fsync: regenerable outputs such as rendered PNG sequences, where throughput matters
};

// Throws std::runtime_error("PATH: what failed: reason"). Keeps the replaced file's permission bits
// (a new file gets 0644). The temporary is removed on every failure path.
void write_file_atomically(const std::filesystem::path& path, std::string_view bytes,
                           Sync sync = Sync::Durable);

}  // namespace qs::base
