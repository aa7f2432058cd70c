// Writing a file so that readers see the old contents or the new, never half a file, and a failed
// write leaves the old file untouched: write a hidden temporary next to the target, then rename().
// Targets that are not regular files are handled by what they are, so nothing the user had is lost:
// a symlink keeps pointing where it did (its target is replaced), a character device or FIFO
// (/dev/null, /dev/stdout, a named pipe) is written in place, anything else is refused.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>

namespace qs::base {

enum class Sync {
  Durable,  // fsync the file before the rename and its folder after: the user's own documents
  Fast,     // no fsync: regenerable outputs such as rendered PNG sequences, where throughput matters
};

// Throws std::runtime_error("PATH: what failed: reason"). Keeps the replaced file's permission bits
// (a new file gets 0644). The temporary is removed on every failure path. Directories, block devices
// and sockets are refused ("PATH: is a directory", ...), as are symlink chains longer than 40 links.
void write_file_atomically(const std::filesystem::path& path, std::string_view bytes,
                           Sync sync = Sync::Durable);

namespace detail {
// Test seam: the system calls the writer makes after it has chosen what to do, replaceable so that
// tests can provoke each failure path and see the order of calls. Production code never changes it.
struct WriterCalls {
  long (*write)(int fd, const void* data, std::size_t size);
  int (*fsync)(int fd);
  int (*close)(int fd);
  int (*rename)(const char* from, const char* to);
};
WriterCalls& writer_calls();
// The name write_file_atomically gives its temporary in `dir` for a target called `name` (before
// mkstemp fills in the XXXXXX): "." + name + ".tmp.XXXXXX", with `name` shortened so the whole
// fits the folder's name limit.
std::string temporary_template(const std::filesystem::path& dir, const std::string& name);
}  // namespace detail

}  // namespace qs::base
