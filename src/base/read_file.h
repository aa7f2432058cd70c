// Reading a whole input file without the ways that can hang or exhaust memory: only regular files
// (a FIFO blocks forever, /dev/zero never ends), opened without blocking, and a size limit that is
// checked before anything is allocated.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

namespace qs::base {

// The file's bytes, or nullopt with `error` set to what went wrong, worded to follow "PATH: ":
// "cannot read: No such file or directory", "is a directory, not a file", "is not a regular file",
// "is larger than the 1 GiB limit", "cannot read: ...". Symlinks are followed.
std::optional<std::string> read_regular_file(const std::filesystem::path& path, std::uintmax_t max_bytes,
                                             std::string& error);

// "64 MiB", "1 GiB", "512 KiB" or "N bytes": a limit as messages print it.
std::string byte_size_text(std::uintmax_t bytes);

}  // namespace qs::base
