// Differential test of the positioned JSON reader against nlohmann::json 3.11.2 (the parser tinygltf
// uses): the same texts are accepted and rejected, and accepted texts give the same values (the rules
// and the by-design differences are in json_oracle.h). The corpus is the project's JSON files,
// hand-written edge cases and generated documents; each is then mutated (fixed seeds, so a failure
// reproduces) and every mutant compared too.
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "io/json.h"
#include "json_oracle.h"

namespace {

namespace qj = qs::io::json;
using qs::test::JsonOracle;

std::string read(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Edge cases both ways: RFC 8259 rules, escapes, UTF-8 boundaries, numbers at the edges of double.
const std::vector<std::string> kHandWritten = {
    "0",
    "-0",
    "-0.0",
    "1e-0",
    "1E+2",
    "123456789012345678901234567890",
    "18446744073709551615",
    "18446744073709551616",
    "-9223372036854775808",
    "-9223372036854775809",
    "9007199254740993",
    "1.7976931348623157e308",
    "1.7976931348623159e308",
    "1e309",
    "-1e999",
    "4.9e-324",
    "2e-324",
    "1e-400",
    "0.1",
    "3.141592653589793238462643383279",
    "[]",
    "{}",
    "[[[]]]",
    "{\"\":{}}",
    "\"\"",
    "\" \"",
    R"("\u0000")",
    R"("\uD834\uDD1E")",
    R"("\uDBFF\uDFFF")",
    R"("\uD800")",
    R"("\uDC00")",
    R"("\uD800\u0041")",
    R"("\/\b\f\n\r\t\\\"")",
    R"("\a")",
    R"("\u12")",
    R"("\u00G0")",
    "\"\x7F\"",
    "\"\x1F\"",
    "\"\xC2\x80\"",
    "\"\xDF\xBF\"",
    "\"\xE0\xA0\x80\"",
    "\"\xE0\x9F\xBF\"",
    "\"\xED\x9F\xBF\"",
    "\"\xED\xA0\x80\"",
    "\"\xEF\xBF\xBF\"",
    "\"\xF0\x90\x80\x80\"",
    "\"\xF4\x8F\xBF\xBF\"",
    "\"\xF4\x90\x80\x80\"",
    "\"\xF5\x80\"",
    "\"\xC0\x80\"",
    "\"\xC1\xBF\"",
    "\"\x80\"",
    "\"\xC3\"",
    "\xEF\xBB\xBF{}",
    "\xEF\xBB{}",
    "\xEF\xBB\xBF",
    " \t\r\n[ 1 , 2 ]\n",
    "[1,]",
    "[,1]",
    "[1 2]",
    "{\"a\":1,}",
    "{\"a\" 1}",
    "{a:1}",
    "{'a':1}",
    "[01]",
    "[-]",
    "[1.]",
    "[.1]",
    "[1e]",
    "[1e+]",
    "[+1]",
    "[-01]",
    "[0x1]",
    "[NaN]",
    "[Infinity]",
    "[-Infinity]",
    "[true",
    "[tru]",
    "[nul]",
    "[null]x",
    "[1]]",
    "{\"a\":1}}",
    "// c\n1",
    "/* c */1",
    "1 /",
    "\"abc",
    "\"a\nb\"",
    "[\"\t\"]",
    std::string("[\0]", 3),
    std::string("\"\0\"", 3),
    "{\"a\":1,\"a\":2,\"b\":[1,{\"a\":3}]}",
    "{\"\\u0061\":1,\"a\":2}",
    "[1e5,1E-5,-1.5e+300,0e0,-0e-0]",
    "\x01",
    "",
    " ",
    "nulll",
    "truefalse",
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
        for (int i = 0, n = pick(5); i < n; ++i)
          s += (i ? "," : "") + ws() + string() + ws() + ":" + value(depth + 1);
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
    s += pick(4) == 0
             ? "0"
             : std::to_string(1 + pick(999999999)) + std::string(std::size_t(pick(3) == 0) * 12, '7');
    if (pick(2)) s += "." + std::to_string(pick(100000));
    if (pick(3) == 0)
      s += std::string(pick(2) ? "e" : "E") + (pick(2) ? "-" : "+") + std::to_string(pick(400));
    return s;
  }
  std::string string() {
    static const char* kParts[] = {"a",
                                   "key",
                                   "\\n",
                                   "\\\"",
                                   "\\\\",
                                   "\\/",
                                   "\\u00e9",
                                   "\\ud83d\\ude00",
                                   "\xC3\xA9",
                                   "\xE2\x82\xAC",
                                   "\xF0\x9F\x98\x80",
                                   " ",
                                   "\\t",
                                   "\\u0000",
                                   "{",
                                   "]"};
    std::string s = "\"";
    for (int i = 0, n = pick(5); i < n; ++i) s += kParts[pick(16)];
    return s + "\"";
  }
};

// Byte-level mutants of s: replace, insert, delete, duplicate a range, truncate.
std::string mutate(const std::string& s, std::mt19937& rng) {
  static const std::string kBytes = std::string("[]{},:\"\\0-+eE.tfnu \n\x80\xBF\xC3\xED\xF0\xF4\x01") + '\0';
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
  for (const char* f : {"assets/animations/skull.json", "tests/cli/data/two_keys.json",
                        "tests/cli/data/warn.json", "tests/cli/data/bad.json", "CMakePresets.json"})
    texts.push_back(read(src / f));
  for (unsigned seed = 1; seed <= 300; ++seed) texts.push_back(Generator(seed).document());
  return texts;
}

TEST(JsonDifferential, CorpusAgreesWithNlohmann) {
  JsonOracle oracle;
  std::size_t accepted = 0;
  for (const std::string& t : corpus()) {
    EXPECT_EQ(oracle.disagreement(t), "") << "text: " << t.substr(0, 200);
    accepted += qj::parse(t).document.has_value();
  }
  // The corpus must exercise both sides.
  EXPECT_GT(accepted, 250u);
  EXPECT_GT(corpus().size() - accepted, 40u);
}

TEST(JsonDifferential, SeededMutationsAgreeWithNlohmann) {
  JsonOracle oracle;
  std::mt19937 rng(20240611);
  std::size_t runs = 0, accepted = 0;
  for (const std::string& t : corpus()) {
    for (int k = 0; k < 60; ++k) {
      const std::string m = mutate(t, rng);
      const std::string why = oracle.disagreement(m);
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
