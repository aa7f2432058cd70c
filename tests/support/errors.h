// error_of: the message of the exception E that f throws, or "(no error)" — for tests that compare an
// error's wording. Another exception type propagates (and fails the test).
#pragma once

#include <functional>
#include <string>

namespace qs::test {

template <typename E>
std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const E& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace qs::test
