// File side of the keyframes format: bounded reading and atomic saving.
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>
#include <system_error>

#include "base/atomic_file.h"
#include "io/keyframes_json.h"

namespace qs::io {

namespace {

LoadResult file_error(const std::string& name, std::string message) {
  LoadResult r;
  r.diagnostics.push_back({name, 0, 0, "", std::move(message), false});
  return r;
}

std::string mib(std::uintmax_t bytes) {
  return std::to_string(bytes >> 20) + " MiB";
}

}  // namespace

LoadResult load_keyframes(const std::filesystem::path& path) {
  const std::string name = path.string();
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    return file_error(name, "is a directory, not a keyframes file");
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  const std::string too_big = "file is too large (the limit is " + mib(kMaxKeyframesFileBytes) + ")";
  if (!ec && size > kMaxKeyframesFileBytes) return file_error(name, too_big);

  std::FILE* f = std::fopen(name.c_str(), "rb");
  if (!f) return file_error(name, std::string("cannot open: ") + std::strerror(errno));
  // Read at most limit + 1 bytes, so pipes and special files are bounded too. A regular file's size
  // is known: reserving it keeps the text at 1x its size (growing by doubling peaks at 1.5x).
  std::string text;
  if (!ec) text.reserve(std::size_t(size) + 1);
  char buf[1 << 16];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) {
    text.append(buf, n);
    if (text.size() > kMaxKeyframesFileBytes) {
      std::fclose(f);
      return file_error(name, too_big);
    }
  }
  const bool read_failed = std::ferror(f) != 0;
  std::fclose(f);
  if (read_failed) return file_error(name, "cannot read the file");
  return parse_keyframes(text, name);
}

void save_keyframes(const std::filesystem::path& path, const anim::Clip& clip) {
  base::write_file_atomically(path, to_json(clip), base::Sync::Durable);
}

}  // namespace qs::io
