// The JSON writer (base/json_write.h): every piece's exact text, written out by hand.
#include <cstdint>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "base/json_write.h"

namespace {

using namespace qs::base::json;

TEST(JsonWrite, StringsAreEscaped) {
  EXPECT_EQ(str("plain"), "\"plain\"");
  EXPECT_EQ(str("say \"hi\" \\ there"), R"("say \"hi\" \\ there")");
  EXPECT_EQ(str(std::string("a\nb\tc\x01\x1f\0", 8)), R"("a\u000ab\u0009c\u0001\u001f\u0000")");
  EXPECT_EQ(str("\xC3\xA9t\xC3\xA9"), "\"\xC3\xA9t\xC3\xA9\"");  // UTF-8 passes as it is
  EXPECT_EQ(str(""), "\"\"");
}

TEST(JsonWrite, Numbers) {
  EXPECT_EQ(num(0.5), "0.5");
  EXPECT_EQ(num(0.1f), "0.100000001");  // a float's own nine digits
  EXPECT_EQ(num(1e10), "1e+10");
  EXPECT_EQ(num(std::uint64_t{18446744073709551615u}), "18446744073709551615");
  EXPECT_EQ(numbers({1.0f, -0.25f, 3e-5f}), "[1, -0.25, 2.99999992e-05]");
  EXPECT_EQ(numbers({}), "[]");
  EXPECT_EQ(numbers({1.0f, 2.0f}, Layout::Compact), "[1,2]");
  EXPECT_STREQ(boolean(true), "true");
  EXPECT_STREQ(boolean(false), "false");
}

TEST(JsonWrite, ObjectsAndArrays) {
  EXPECT_EQ(object({{"a", num(1.0)}, {"b", str("x")}}), R"({"a": 1, "b": "x"})");
  EXPECT_EQ(object({{"a", num(1.0)}, {"b", "[0]"}}, Layout::Compact), R"({"a":1,"b":[0]})");
  EXPECT_EQ(object({}), "{}");
  const std::vector<Field> fields = {{"key \"q\"", "null"}};
  EXPECT_EQ(object(fields), R"({"key \"q\"": null})");
  const std::vector<int> items = {1, 2, 3};
  const auto each = [](int i) { return std::to_string(i * 2); };
  EXPECT_EQ(array(items, each), "[2, 4, 6]");
  EXPECT_EQ(array(items, each, Layout::Compact), "[2,4,6]");
  EXPECT_EQ(array(std::vector<int>{}, each), "[]");
}

TEST(JsonWrite, DocumentIsOneFieldPerLine) {
  EXPECT_EQ(document({{"a", "1"}, {"b", object({{"c", "true"}})}}),
            "{\n  \"a\": 1,\n  \"b\": {\"c\": true}\n}\n");
  EXPECT_EQ(document({}), "{\n\n}\n");
}

}  // namespace
