// One message about an input file, compiler style: "file:line:col: path: message".
#pragma once

#include <string>
#include <vector>

namespace qs::io {

struct Diagnostic {
  std::string file;  // the file name as the user gave it
  int line = 0;      // 1-based; 0 when the message is about the whole file (e.g. it cannot be opened)
  int column = 0;
  std::string path;  // where in the document, e.g. "keyframes[2].time"; empty for the document itself
  std::string message;
  bool warning = false;

  // "file:line:col: path: message"; "warning: " goes before the path for warnings. Parts that are
  // unknown (line 0, empty path) are left out.
  std::string to_string() const;
};

bool has_errors(const std::vector<Diagnostic>& ds);

}  // namespace qs::io
