// The app's name for the one JSON writer, base/json_write.h (the window's --report, `bench --json`):
// json::str, num, boolean, object, document and array, as the app has always called them.
#pragma once

#include "base/json_write.h"

namespace qs::app::json {

using base::json::array;
using base::json::boolean;
using base::json::document;
using base::json::Field;
using base::json::num;
using base::json::numbers;
using base::json::object;
using base::json::str;

}  // namespace qs::app::json
