#include "io/diagnostic.h"

namespace qs::io {

std::string Diagnostic::to_string() const {
  std::string s = file;
  if (line > 0) s += ":" + std::to_string(line) + ":" + std::to_string(column);
  s += ": ";
  if (warning) s += "warning: ";
  if (!path.empty()) s += path + ": ";
  s += message;
  return s;
}

bool has_errors(const std::vector<Diagnostic>& ds) {
  for (const Diagnostic& d : ds) {
    if (!d.warning) return true;
  }
  return false;
}

}  // namespace qs::io
