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
  EXPECT_FALSE(r.document.has_value());
  EXPECT_EQ(r.error->pos.line, line) << text;
  EXPECT_EQ(r.error->pos.column, column) << text;
  EXPECT_EQ(r.error->message, message) << text;
}

TEST(Json, ScalarsAndContainers) {
  const auto r = parse(R"({"a": [1, -2.5e1, true, false, null, "x\n\u00e9\ud83d\ude00"], "b": {}})");
  ASSERT_TRUE(r.document) << r.error->message;
  const auto root = r.document->root();
  ASSERT_EQ(root.type(), Type::Object);
  ASSERT_EQ(root.size(), 2u);
  const auto a = (*root.members().begin()).value;
  ASSERT_EQ(a.size(), 6u);
  EXPECT_EQ(a.item(0).number(), 1.0);
  EXPECT_EQ(a.item(1).number(), -25.0);
  EXPECT_EQ(a.item(1).text(), "-2.5e1");
  EXPECT_TRUE(a.item(2).boolean());
  EXPECT_EQ(a.item(3).type(), Type::Boolean);
  EXPECT_FALSE(a.item(3).boolean());
  EXPECT_EQ(a.item(4).type(), Type::Null);
  EXPECT_EQ(a.item(5).text(), "x\n\xC3\xA9\xF0\x9F\x98\x80");
  EXPECT_EQ(root.find("b")->value.type(), Type::Object);
  EXPECT_FALSE(root.find("c").has_value());
}

TEST(Json, PositionsOfValuesAndKeys) {
  // Line 2 has a tab (one column) and line 3 a two-byte character (one column), then CRLF.
  const std::string text = "{\n\t\"k\": [10,\n \"\xC3\xA9\", 7],\r\n  \"m\":true}";
  const auto r = parse(text);
  ASSERT_TRUE(r.document) << r.error->message;
  auto it = r.document->root().members().begin();
  const auto m0 = *it++;
  EXPECT_EQ(m0.key.pos().line, 2);
  EXPECT_EQ(m0.key.pos().column, 2);
  EXPECT_EQ(m0.value.pos().line, 2);
  EXPECT_EQ(m0.value.pos().column, 7);
  EXPECT_EQ(m0.value.item(0).pos().column, 8);
  EXPECT_EQ(m0.value.item(1).pos().line, 3);
  EXPECT_EQ(m0.value.item(1).pos().column, 2);
  EXPECT_EQ(m0.value.item(2).pos().column, 7);
  const auto m1 = *it;
  EXPECT_EQ(m1.key.pos().line, 4);
  EXPECT_EQ(m1.key.pos().column, 3);
  EXPECT_EQ(m1.value.pos().column, 7);
}

TEST(Json, OutOfRangeNumberIsKeptNotRejected) {
  const auto r = parse("[1e999, -1e999, 1e-999]");
  ASSERT_TRUE(r.document);
  EXPECT_TRUE(r.document->root().item(0).out_of_range());
  EXPECT_TRUE(r.document->root().item(1).out_of_range());
  EXPECT_EQ(r.document->root().item(0).text(), "1e999");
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
  ASSERT_TRUE(r.document);
  EXPECT_EQ(r.document->root().size(), 1u);
}

TEST(Json, DepthLimit) {
  EXPECT_TRUE(parse(std::string(64, '[') + std::string(64, ']')).document);
  expect_error(std::string(65, '[') + std::string(65, ']'), 1, 65, "nesting deeper than 64 levels");
  expect_error("{\"a\":" + std::string(64, '['), 1, 69, "nesting deeper than 64 levels");
}

// Positions come from checkpoints every few KiB plus a scan: check them far into a long text, where
// the expected line:column is known by construction (every item line is `  "é",`, so item i sits on
// line i + 2, column 3, with a two-byte character that counts as one column before each comma).
TEST(Json, PositionsFarIntoALongText) {
  std::string text = "[\n";
  const int n = 20000;
  for (int i = 0; i < n; ++i) text += std::string("  \"\xC3\xA9\"") + (i + 1 < n ? ",\n" : "\n");
  text += "]";
  const auto r = parse(text);
  ASSERT_TRUE(r.document) << r.error->message;
  int i = 0;
  for (const auto v : r.document->root().items()) {
    if (i % 997 == 0 || i == n - 1) {
      EXPECT_EQ(v.pos(), (qs::io::json::Position{i + 2, 3})) << i;
      EXPECT_EQ(v.text(), "\xC3\xA9");
    }
    ++i;
  }
  EXPECT_EQ(i, n);
  // Looked up out of order, too.
  EXPECT_EQ(r.document->root().item(n - 1).pos().line, n + 1);
  EXPECT_EQ(r.document->root().item(3).pos().line, 5);
}

TEST(Json, EscapedStringsAndKeysDecodeOnDemand) {
  const auto r = parse(R"({"a\u0062": "\"\\\/\b\f\n\r\t\u00e9\ud83d\ude00", "ab": 2, "plain": "x"})");
  ASSERT_TRUE(r.document);
  const auto root = r.document->root();
  const auto m = *root.members().begin();
  EXPECT_EQ(m.key.text(), "ab");
  EXPECT_TRUE(m.key.text_equals("ab"));
  EXPECT_EQ(m.value.text(), "\"\\/\b\f\n\r\t\xC3\xA9\xF0\x9F\x98\x80");
  // find() returns the first of duplicate keys, however they are spelled.
  EXPECT_EQ(root.find("ab")->value.type(), qs::io::json::Type::String);
  EXPECT_EQ(root.size(), 3u);
  EXPECT_EQ(root.find("plain")->value.text(), "x");
  EXPECT_FALSE(root.find("a").has_value());
}

// The bound the memory guarantee rests on: at most (n + 1) / 2 values in n bytes.
TEST(Json, AtMostOneValuePerTwoBytes) {
  for (const std::string text :
       {"0", "[0,0,0,0]", "{\"\":0,\"\":[]}", "[[],[[]],{}]", "[1,\"\",true,null]"}) {
    const auto r = parse(text);
    ASSERT_TRUE(r.document) << text;
    EXPECT_LE(r.document->value_count(), (text.size() + 1) / 2) << text;
  }
  EXPECT_EQ(parse("[0,0,0,0]").document->value_count(), 5u);
  EXPECT_EQ(parse("{\"a\":[1,{}]}").document->value_count(), 5u);  // object, key, array, 1, {}
}

}  // namespace
