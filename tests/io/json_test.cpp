// The positioned JSON reader: values, line:column of every value and key, strict RFC 8259 errors.
#include <gtest/gtest.h>

#include "io/json.h"

namespace {

using qs::io::json::parse;
using qs::io::json::Type;

// Expects a syntax error at line:column with exactly this message.
void expect_error(std::string_view text, int line, int column, const std::string& message) {
  const auto r = parse(text);
  ASSERT_TRUE(r.error.has_value()) << text;
  EXPECT_FALSE(r.value.has_value());
  EXPECT_EQ(r.error->pos.line, line) << text;
  EXPECT_EQ(r.error->pos.column, column) << text;
  EXPECT_EQ(r.error->message, message) << text;
}

TEST(Json, ScalarsAndContainers) {
  const auto r = parse(R"({"a": [1, -2.5e1, true, false, null, "x\n\u00e9\ud83d\ude00"], "b": {}})");
  ASSERT_TRUE(r.value) << r.error->message;
  const auto& root = *r.value;
  ASSERT_EQ(root.type, Type::Object);
  ASSERT_EQ(root.members.size(), 2u);
  const auto& a = root.members[0].value;
  ASSERT_EQ(a.items.size(), 6u);
  EXPECT_EQ(a.items[0].number, 1.0);
  EXPECT_EQ(a.items[1].number, -25.0);
  EXPECT_EQ(a.items[1].text, "-2.5e1");
  EXPECT_TRUE(a.items[2].boolean);
  EXPECT_EQ(a.items[3].type, Type::Boolean);
  EXPECT_FALSE(a.items[3].boolean);
  EXPECT_EQ(a.items[4].type, Type::Null);
  EXPECT_EQ(a.items[5].text, "x\n\xC3\xA9\xF0\x9F\x98\x80");
  EXPECT_EQ(root.find("b")->value.type, Type::Object);
  EXPECT_EQ(root.find("c"), nullptr);
}

TEST(Json, PositionsOfValuesAndKeys) {
  // Line 2 has a tab (one column) and line 3 a two-byte character (one column), then CRLF.
  const std::string text = "{\n\t\"k\": [10,\n \"\xC3\xA9\", 7],\r\n  \"m\":true}";
  const auto r = parse(text);
  ASSERT_TRUE(r.value) << r.error->message;
  const auto& m0 = r.value->members[0];
  EXPECT_EQ(m0.key_pos.line, 2);
  EXPECT_EQ(m0.key_pos.column, 2);
  EXPECT_EQ(m0.value.pos.line, 2);
  EXPECT_EQ(m0.value.pos.column, 7);
  EXPECT_EQ(m0.value.items[0].pos.column, 8);
  EXPECT_EQ(m0.value.items[1].pos.line, 3);
  EXPECT_EQ(m0.value.items[1].pos.column, 2);
  EXPECT_EQ(m0.value.items[2].pos.column, 7);
  const auto& m1 = r.value->members[1];
  EXPECT_EQ(m1.key_pos.line, 4);
  EXPECT_EQ(m1.key_pos.column, 3);
  EXPECT_EQ(m1.value.pos.column, 7);
}

TEST(Json, OutOfRangeNumberIsKeptNotRejected) {
  const auto r = parse("[1e999, -1e999, 1e-999]");
  ASSERT_TRUE(r.value);
  EXPECT_TRUE(r.value->items[0].out_of_range);
  EXPECT_TRUE(r.value->items[1].out_of_range);
  EXPECT_EQ(r.value->items[0].text, "1e999");
}

TEST(Json, SyntaxErrors) {
  expect_error("", 1, 1, "expected a value, got end of input");
  expect_error("{\"a\": 1 \"b\": 2}", 1, 9, "expected ',' or '}' after an object member, got character '\"'");
  expect_error("[1, 2,]", 1, 7, "trailing comma before ']'");
  expect_error("{\"a\": 1,}", 1, 9, "trailing comma before '}'");
  expect_error("[1 2]", 1, 4, "expected ',' or ']' after an array element, got character '2'");
  expect_error("{\"a\" 1}", 1, 6, "expected ':' after the key \"a\", got character '1'");
  expect_error("{a: 1}", 1, 2, "expected a string key in double quotes, got character 'a'");
  expect_error("['a']", 1, 2, "strings must use double quotes");
  expect_error("[1] // note", 1, 5, "comments are not allowed in JSON");
  expect_error("[1]\n]", 2, 1, "unexpected character ']' after the JSON value");
  expect_error("[\"abc", 1, 2, "unterminated string");
  expect_error("[\"a\nb\"]", 1, 4, "unterminated string (raw newline inside a string)");
  expect_error("[\"a\tb\"]", 1, 4, "control character in string (escape it)");
  expect_error("[\"a\\qb\"]", 1, 4, "invalid escape sequence in string");
  expect_error("[\"\\u12G4\"]", 1, 7, "expected 4 hex digits after \\u");
  expect_error("[\"\\ud800\"]", 1, 3, "unpaired UTF-16 surrogate in \\u escape");
  expect_error("[\"\xC3(\"]", 1, 3, "invalid UTF-8 in string");
  expect_error("[\"\xC0\xAF\"]", 1, 3, "invalid UTF-8 in string");      // overlong '/'
  expect_error("[\"\xED\xA0\x80\"]", 1, 3, "invalid UTF-8 in string");  // encoded surrogate
  expect_error("[01]", 1, 2, "numbers must not have leading zeros");
  expect_error("[1.]", 1, 4, "expected a digit after the decimal point");
  expect_error("[1e]", 1, 4, "expected a digit in the exponent");
  expect_error("[-]", 1, 3, "expected a digit after '-'");
  expect_error("[+1]", 1, 2, "expected a value, got character '+'");
  expect_error("[.5]", 1, 2, "expected a value, got character '.'");
  expect_error("[NaN]", 1, 2, "NaN and Infinity are not JSON numbers");
  expect_error("[-Infinity]", 1, 3, "NaN and Infinity are not JSON numbers");
  expect_error("[tru]", 1, 2, "expected a value, got character 't'");
  expect_error("[\x01]", 1, 2, "expected a value, got byte 0x01");
}

TEST(Json, ByteOrderMarkIsSkipped) {
  const auto r = parse("\xEF\xBB\xBF[1]");
  ASSERT_TRUE(r.value);
  EXPECT_EQ(r.value->items.size(), 1u);
}

TEST(Json, DepthLimit) {
  EXPECT_TRUE(parse(std::string(64, '[') + std::string(64, ']')).value);
  expect_error(std::string(65, '[') + std::string(65, ']'), 1, 65, "nesting deeper than 64 levels");
  expect_error("{\"a\":" + std::string(64, '['), 1, 69, "nesting deeper than 64 levels");
}

}  // namespace
