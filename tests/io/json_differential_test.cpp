// Differential test of the positioned JSON reader against nlohmann::json 3.11.2 (the parser tinygltf
// uses): the same texts are accepted and rejected, and accepted texts give the same values. The
// corpus is the project's JSON files, hand-written edge cases and generated documents; each is then
// mutated (fixed seeds, so a failure reproduces) and every mutant compared too.
//
// Where the two differ by design, the oracle says so explicitly:
// - nesting: ours refuses more than 64 levels, nlohmann has no limit;
// - numbers beyond double: ours keeps them flagged out_of_range (the validator reports them),
//   nlohmann refuses overflow and turns underflow into 0 or a denormal;
// - duplicate keys: ours keeps every member in order, nlohmann the last one.
#include <cfloat>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "io/json.h"

static_assert(NLOHMANN_JSON_VERSION_MAJOR == 3 && NLOHMANN_JSON_VERSION_MINOR == 11,
              "the oracle's behaviour was checked against nlohmann::json 3.11");

namespace {

namespace qj = qs::io::json;
using Nl = nlohmann::json;

// Why two parses of one text disagree, or "" when they agree.
class Compare {
 public:
  std::string text(std::string_view s) {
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
    const double theirs = j.is_number_unsigned() ? double(j.get<std::uint64_t>())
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

std::string read(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Edge cases both ways: RFC 8259 rules, escapes, UTF-8 boundaries, numbers at the edges of double.
const std::vector<std::string> kHandWritten = {
    "0", "-0", "-0.0", "1e-0", "1E+2", "123456789012345678901234567890", "18446744073709551615",
    "18446744073709551616", "-9223372036854775808", "-9223372036854775809", "9007199254740993",
    "1.7976931348623157e308", "1.7976931348623159e308", "1e309", "-1e999", "4.9e-324", "2e-324", "1e-400",
    "0.1", "3.141592653589793238462643383279", "[]", "{}", "[[[]]]", "{\"\":{}}", "\"\"", "\" \"",
    R"("\u0000")", R"("\uD834\uDD1E")", R"("\uDBFF\uDFFF")", R"("\uD800")", R"("\uDC00")", R"("\uD800\u0041")",
    R"("\/\b\f\n\r\t\\\"")", R"("\a")", R"("\u12")", R"("\u00G0")", "\"\x7F\"", "\"\x1F\"", "\"\xC2\x80\"",
    "\"\xDF\xBF\"", "\"\xE0\xA0\x80\"", "\"\xE0\x9F\xBF\"", "\"\xED\x9F\xBF\"", "\"\xED\xA0\x80\"",
    "\"\xEF\xBF\xBF\"", "\"\xF0\x90\x80\x80\"", "\"\xF4\x8F\xBF\xBF\"", "\"\xF4\x90\x80\x80\"", "\"\xF5\x80\"",
    "\"\xC0\x80\"", "\"\xC1\xBF\"", "\"\x80\"", "\"\xC3\"", "\xEF\xBB\xBF{}", "\xEF\xBB{}", "\xEF\xBB\xBF",
    " \t\r\n[ 1 , 2 ]\n", "[1,]", "[,1]", "[1 2]", "{\"a\":1,}", "{\"a\" 1}", "{a:1}", "{'a':1}", "[01]",
    "[-]", "[1.]", "[.1]", "[1e]", "[1e+]", "[+1]", "[-01]", "[0x1]", "[NaN]", "[Infinity]", "[-Infinity]",
    "[true", "[tru]", "[nul]", "[null]x", "[1]]", "{\"a\":1}}", "// c\n1", "/* c */1", "1 /", "\"abc",
    "\"a\nb\"", "[\"\t\"]", std::string("[\0]", 3), std::string("\"\0\"", 3), "{\"a\":1,\"a\":2,\"b\":[1,{\"a\":3}]}",
    "{\"\\u0061\":1,\"a\":2}", "[1e5,1E-5,-1.5e+300,0e0,-0e-0]", "\x01", "", " ", "nulll", "truefalse",
};

// A random JSON document (depth <= 6), with escapes, UTF-8, unusual numbers and duplicate keys.
class Generator {
 public:
  explicit Generator(unsigned seed) : rng_(seed) {}
  std::string document() { return value(0); }

 private:
  std::mt19937 rng_;
  int pick(int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng_); }

  std::string value(int depth) {
    switch (depth >= 6 ? pick(5) : pick(7)) {
      case 0:
        return pick(2) ? "true" : "false";
      case 1:
        return "null";
      case 2:
        return number();
      case 3:
      case 4:
        return string();
      case 5: {
        std::string s = "[";
        for (int i = 0, n = pick(5); i < n; ++i) s += (i ? "," : "") + ws() + value(depth + 1) + ws();
        return s + "]";
      }
      default: {
        std::string s = "{";
        for (int i = 0, n = pick(5); i < n; ++i) s += (i ? "," : "") + ws() + string() + ws() + ":" + value(depth + 1);
        return s + "}";
      }
    }
  }
  std::string ws() {
    static const char* kWs[] = {"", "", " ", "\n", "\t", "\r\n  "};
    return kWs[pick(6)];
  }
  std::string number() {
    std::string s = pick(3) == 0 ? "-" : "";
    s += pick(4) == 0 ? "0" : std::to_string(1 + pick(999999999)) + std::string(std::size_t(pick(3) == 0) * 12, '7');
    if (pick(2)) s += "." + std::to_string(pick(100000));
    if (pick(3) == 0) s += std::string(pick(2) ? "e" : "E") + (pick(2) ? "-" : "+") + std::to_string(pick(400));
    return s;
  }
  std::string string() {
    static const char* kParts[] = {"a", "key", "\\n", "\\\"", "\\\\", "\\/", "\\u00e9", "\\ud83d\\ude00", "\xC3\xA9",
                                   "\xE2\x82\xAC", "\xF0\x9F\x98\x80", " ", "\\t", "\\u0000", "{", "]"};
    std::string s = "\"";
    for (int i = 0, n = pick(5); i < n; ++i) s += kParts[pick(16)];
    return s + "\"";
  }
};

// Byte-level mutants of s: replace, insert, delete, duplicate a range, truncate.
std::string mutate(const std::string& s, std::mt19937& rng) {
  static const std::string kBytes = std::string("[]{},:\"\\0-+eE.tfnu \n\x80\xBF\xC3\xED\xF0\xF4\x01", 30) + '\0';
  auto pick = [&](std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng); };
  std::string m = s;
  const int edits = 1 + int(pick(3));
  for (int e = 0; e < edits; ++e) {
    const std::size_t at = m.empty() ? 0 : pick(m.size());
    const char byte = pick(4) == 0 ? char(pick(256)) : kBytes[pick(kBytes.size())];
    switch (pick(5)) {
      case 0:
        if (!m.empty()) m[at] = byte;
        break;
      case 1:
        m.insert(m.begin() + std::ptrdiff_t(at), byte);
        break;
      case 2:
        if (!m.empty()) m.erase(at, 1);
        break;
      case 3:
        if (!m.empty()) m.insert(at, m.substr(at, 1 + pick(8)));
        break;
      default:
        m.resize(at);
    }
  }
  return m;
}

std::vector<std::string> corpus() {
  std::vector<std::string> texts = kHandWritten;
  const std::filesystem::path src(QS_SOURCE_DIR);
  for (const char* f : {"assets/animations/skull.json", "tests/cli/data/two_keys.json", "tests/cli/data/warn.json",
                        "tests/cli/data/bad.json", "CMakePresets.json"})
    texts.push_back(read(src / f));
  for (unsigned seed = 1; seed <= 300; ++seed) texts.push_back(Generator(seed).document());
  return texts;
}

TEST(JsonDifferential, CorpusAgreesWithNlohmann) {
  Compare compare;
  std::size_t accepted = 0;
  for (const std::string& t : corpus()) {
    EXPECT_EQ(compare.text(t), "") << "text: " << t.substr(0, 200);
    accepted += qj::parse(t).document.has_value();
  }
  // The corpus must exercise both sides.
  EXPECT_GT(accepted, 250u);
  EXPECT_GT(corpus().size() - accepted, 40u);
}

TEST(JsonDifferential, SeededMutationsAgreeWithNlohmann) {
  Compare compare;
  std::mt19937 rng(20240611);
  std::size_t runs = 0, accepted = 0;
  for (const std::string& t : corpus()) {
    for (int k = 0; k < 60; ++k) {
      const std::string m = mutate(t, rng);
      const std::string why = compare.text(m);
      ++runs;
      accepted += qj::parse(m).document.has_value();
      if (!why.empty()) {
        ADD_FAILURE() << why << "\nmutant: " << ::testing::PrintToString(m.substr(0, 300));
        return;
      }
    }
  }
  EXPECT_GT(runs, 20000u);
  EXPECT_GT(accepted, runs / 20);  // enough mutants stay valid for values to be compared
}

}  // namespace
