// Reading a model file for the loaders: the same wording for a missing file everywhere, and the
// bounded read of base/read_file.h (regular files only, at most kMaxModelFileBytes).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <system_error>

#include "assets/mesh.h"
#include "base/read_file.h"

namespace qs::assets {

// Throws LoadError("NAME: cannot open file") when there is no regular file at `path`, and
// LoadError("NAME: <why>") when it cannot be read ("cannot read: Permission denied", too large).
inline std::string read_model_file(const std::filesystem::path& path, const std::string& name) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw LoadError(name + ": cannot open file");
  std::string error;
  std::optional<std::string> bytes = base::read_regular_file(path, kMaxModelFileBytes, error);
  if (!bytes) throw LoadError(name + ": " + error);
  return std::move(*bytes);
}

}  // namespace qs::assets
