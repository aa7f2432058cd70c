// Differential fuzzing of the positioned JSON reader against nlohmann::json (tests/io/json_oracle.h):
// any disagreement on accept/reject or on a value is a crash. Accepted documents are also walked
// through every accessor (positions, decoded text, numbers).
#include <cstddef>
#include <cstdint>

#include "fuzz_util.h"
#include "io/json.h"
#include "json_oracle.h"

namespace {

void walk(const qs::io::json::Value& v, int depth) {
  qs::fuzz::require(depth <= qs::base::kMaxJsonDepth + 1);
  const qs::io::json::Position p = v.pos();
  qs::fuzz::require(p.line >= 1 && p.column >= 1);
  (void)v.text();
  (void)v.number();
  for (const qs::io::json::Value item : v.items()) walk(item, depth + 1);
  for (const qs::io::json::Member m : v.members()) {
    qs::fuzz::require(m.key.is(qs::io::json::Type::String));
    walk(m.value, depth + 1);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = qs::fuzz::bytes(data, size);
  qs::test::JsonOracle oracle;
  qs::fuzz::require(oracle.disagreement(text).empty());
  const qs::io::json::ParseResult r = qs::io::json::parse(text);
  if (r.document) {
    qs::fuzz::require(r.document->value_count() <= (size + 1) / 2);
    walk(r.document->root(), 0);
  }
  return 0;
}
