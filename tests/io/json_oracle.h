// The oracle of the JSON differential test and fuzz target: compares the positioned reader with
// nlohmann::json 3.11.2 (the parser tinygltf uses) on one text. Where the two differ by design it
// says so explicitly:
// - nesting: ours refuses more than 64 levels, nlohmann has no limit;
// - numbers beyond double: ours keeps them flagged out_of_range (the validator reports them),
//   nlohmann refuses overflow and turns underflow into 0 or a denormal;
// - duplicate keys: ours keeps every member in order, nlohmann the last one;
// - a NUL byte outside strings: nlohmann takes it for the end of the input.
#pragma once

#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/json.h"

static_assert(NLOHMANN_JSON_VERSION_MAJOR == 3 && NLOHMANN_JSON_VERSION_MINOR == 11,
              "the oracle's behaviour was checked against nlohmann::json 3.11");

namespace qs::test {

namespace qj = qs::io::json;
using Nl = nlohmann::json;

// Why our parse of a text and nlohmann's disagree, or "" when they agree.
class JsonOracle {
 public:
  std::string disagreement(std::string_view s) {
    const qj::ParseResult ours = qj::parse(s);
    if (nul_outside_strings(s)) return ours.error ? "" : "ours accepts a NUL byte outside strings";
    const Nl theirs = Nl::parse(s.begin(), s.end(), nullptr, /*allow_exceptions=*/false);
    if (ours.error) {
      if (ours.error->message.find("nesting deeper than") != std::string::npos) return "";  // by design
      if (!theirs.is_discarded()) return "ours rejects (" + ours.error->message + "), nlohmann accepts";
      return "";
    }
    if (theirs.is_discarded())  // nlohmann refuses a number beyond ±DBL_MAX: by design
      return overflows(ours.document->root()) ? "" : "ours accepts, nlohmann rejects";
    return value(ours.document->root(), theirs, "$");
  }

 private:
  // nlohmann takes a NUL byte outside a string for the end of the input (C-string style) and accepts
  // "1\0junk"; RFC 8259 has no such rule, so there only "ours rejects" is checked.
  static bool nul_outside_strings(std::string_view s) {
    bool in_string = false;
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (in_string && s[i] == '\\') {
        ++i;
      } else if (s[i] == '"') {
        in_string = !in_string;
      } else if (!in_string && s[i] == '\0') {
        return true;
      }
    }
    return false;
  }

  // Whether any number under v is beyond ±DBL_MAX (strtod says ±HUGE_VAL).
  static bool overflows(const qj::Value& v) {
    if (v.is(qj::Type::Number)) return v.out_of_range() && std::isinf(std::strtod(v.text().c_str(), nullptr));
    for (const qj::Value item : v.items())
      if (overflows(item)) return true;
    for (const qj::Member m : v.members())
      if (overflows(m.value)) return true;
    return false;
  }

  std::string value(const qj::Value& v, const Nl& j, const std::string& at) {
    switch (v.type()) {
      case qj::Type::Null:
        return j.is_null() ? "" : at + ": null vs " + j.dump();
      case qj::Type::Boolean:
        return j.is_boolean() && j.get<bool>() == v.boolean() ? "" : at + ": boolean vs " + j.dump();
      case qj::Type::String:
        return j.is_string() && j.get<std::string>() == v.text() ? "" : at + ": string vs " + j.dump();
      case qj::Type::Number:
        return number(v, j, at);
      case qj::Type::Array:
        return array(v, j, at);
      case qj::Type::Object:
        return object(v, j, at);
    }
    return at + ": unknown type";
  }

  std::string number(const qj::Value& v, const Nl& j, const std::string& at) {
    if (v.out_of_range()) {
      // nlohmann accepted the text, so this is an underflow: it has 0 or a denormal there.
      return j.is_number() && std::fabs(j.get<double>()) < DBL_MIN ? "" : at + ": underflow vs " + j.dump();
    }
    if (!j.is_number()) return at + ": number vs " + j.dump();
    const double theirs = j.is_number_unsigned()  ? double(j.get<std::uint64_t>())
                          : j.is_number_integer() ? double(j.get<std::int64_t>())
                                                  : j.get<double>();
    return theirs == v.number() ? "" : at + ": " + v.text() + " vs " + j.dump();
  }

  std::string array(const qj::Value& v, const Nl& j, const std::string& at) {
    if (!j.is_array() || j.size() != v.size()) return at + ": array vs " + j.dump().substr(0, 80);
    std::size_t i = 0;
    for (const qj::Value item : v.items()) {
      const std::string why = value(item, j[i], at + "[" + std::to_string(i) + "]");
      if (!why.empty()) return why;
      ++i;
    }
    return "";
  }

  std::string object(const qj::Value& v, const Nl& j, const std::string& at) {
    if (!j.is_object()) return at + ": object vs " + j.dump().substr(0, 80);
    // nlohmann keeps the last of duplicate keys: compare that one, and the number of distinct keys.
    std::vector<std::pair<std::string, qj::Value>> last;
    for (const qj::Member m : v.members()) {
      const std::string k = m.key.text();
      bool seen = false;
      for (auto& [name, value] : last)
        if (name == k) value = m.value, seen = true;
      if (!seen) last.emplace_back(k, m.value);
    }
    if (last.size() != j.size()) return at + ": " + std::to_string(last.size()) + " keys vs " + j.dump();
    for (const auto& [name, member] : last) {
      const auto it = j.find(name);
      if (it == j.end()) return at + ": key \"" + name + "\" missing in nlohmann's";
      const std::string why = value(member, *it, at + "." + name);
      if (!why.empty()) return why;
    }
    return "";
  }
};

}  // namespace qs::test
