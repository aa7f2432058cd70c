#include "app/core/status_log.h"

namespace qs::app {

void StatusLog::update(const std::string& status, const std::string& keys_error) {
  if (status != status_) {
    status_ = status;
    if (!status_.empty()) std::fprintf(log_, "window: %s\n", status_.c_str());
  }
  if (keys_error != error_) {
    error_ = keys_error;
    if (error_.rfind("edit:", 0) == 0) std::fprintf(log_, "window: %s\n", error_.c_str());
  }
}

}  // namespace qs::app
