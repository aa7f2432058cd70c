// Every status-line message also goes to the log, once per change, and so does an edit's error from the
// keyframe table (reload errors are logged by LiveKeyframes itself): a run's log tells what the user saw.
#pragma once

#include <cstdio>
#include <string>

namespace qs::app {

class StatusLog {
 public:
  explicit StatusLog(std::FILE* log = stderr) : log_(log) {}
  // Once per frame with the status line and LiveKeyframes::error(): logs "window: MESSAGE" for a status
  // that changed to a non-empty one, and for a keyframes error that changed to one starting "edit:".
  void update(const std::string& status, const std::string& keys_error);

 private:
  std::FILE* log_;
  std::string status_, error_;  // as last seen
};

}  // namespace qs::app
