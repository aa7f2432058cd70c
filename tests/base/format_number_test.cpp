// Numbers as text (base/format_number.h): exact strings written out by hand, printf's %g as the oracle
// for the fixed-digits form, random floats and doubles read back bit-identical, and the same text in a
// locale whose decimal point is a comma.
#include <clocale>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "base/format_number.h"

#include "support/files.h"

namespace {

using qs::base::kFloatDigits;
using qs::base::kMessageDigits;
using qs::base::shortest;
using qs::base::significant;

std::string printf_g(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

float float_from_bits(std::uint32_t bits) {
  float f;
  std::memcpy(&f, &bits, sizeof f);
  return f;
}

double double_from_bits(std::uint64_t bits) {
  double d;
  std::memcpy(&d, &bits, sizeof d);
  return d;
}

std::uint32_t bits_of(float f) {
  std::uint32_t b;
  std::memcpy(&b, &f, sizeof b);
  return b;
}

std::uint64_t bits_of(double d) {
  std::uint64_t b;
  std::memcpy(&b, &d, sizeof b);
  return b;
}

TEST(FormatNumber, ShortestFloatsByHand) {
  EXPECT_EQ(shortest(0.1f), "0.1");
  EXPECT_EQ(shortest(30.0f), "30");
  EXPECT_EQ(shortest(0.25f), "0.25");
  EXPECT_EQ(shortest(1e-7f), "1e-07");
  EXPECT_EQ(shortest(1.0f / 3.0f), "0.33333334");
  EXPECT_EQ(shortest(1.0000001f), "1.0000001");
  EXPECT_EQ(shortest(-2.5f), "-2.5");
  EXPECT_EQ(shortest(0.0f), "0");
  EXPECT_EQ(shortest(-0.0f), "-0");
  EXPECT_EQ(shortest(std::numeric_limits<float>::max()), "3.4028235e+38");
  EXPECT_EQ(shortest(std::numeric_limits<float>::denorm_min()), "1e-45");
  EXPECT_EQ(shortest(std::numeric_limits<float>::infinity()), "inf");
  EXPECT_EQ(shortest(-std::numeric_limits<float>::infinity()), "-inf");
  EXPECT_EQ(shortest(std::numeric_limits<float>::quiet_NaN()), "nan");
}

TEST(FormatNumber, ShortestDoublesByHand) {
  EXPECT_EQ(shortest(0.1), "0.1");
  EXPECT_EQ(shortest(double(0.1f)), "0.10000000149011612");  // a float widened keeps its binary value
  EXPECT_EQ(shortest(1e21), "1e+21");
  EXPECT_EQ(shortest(123456.0), "123456");
  EXPECT_EQ(shortest(std::numeric_limits<double>::max()), "1.7976931348623157e+308");
  EXPECT_EQ(shortest(-std::numeric_limits<double>::min()), "-2.2250738585072014e-308");
}

// The pose contract: %.9g of the float widened to double.
TEST(FormatNumber, FloatDigitsByHand) {
  EXPECT_EQ(significant(0.1f, kFloatDigits), "0.100000001");
  EXPECT_EQ(significant(0.5f, kFloatDigits), "0.5");
  EXPECT_EQ(significant(1.0f, kFloatDigits), "1");
  EXPECT_EQ(significant(-0.0f, kFloatDigits), "-0");
  EXPECT_EQ(significant(123456789.0, kFloatDigits), "123456789");
  EXPECT_EQ(significant(1234567890.0, kFloatDigits), "1.23456789e+09");
  EXPECT_EQ(significant(1e10, kFloatDigits), "1e+10");
  EXPECT_EQ(significant(0.0001, kFloatDigits), "0.0001");
  EXPECT_EQ(significant(0.00001, kFloatDigits), "1e-05");
  EXPECT_EQ(significant(0.70710677f, kFloatDigits), "0.707106769");
  EXPECT_EQ(significant(std::numeric_limits<float>::max(), kFloatDigits), "3.40282347e+38");
  EXPECT_EQ(significant(std::numeric_limits<double>::infinity(), kFloatDigits), "inf");
}

// The message contract: %.6g.
TEST(FormatNumber, MessageDigitsByHand) {
  EXPECT_EQ(significant(1.00199997, kMessageDigits), "1.002");
  EXPECT_EQ(significant(1e6, kMessageDigits), "1e+06");
  EXPECT_EQ(significant(999999.0, kMessageDigits), "999999");
  EXPECT_EQ(significant(0.5, kMessageDigits), "0.5");
  EXPECT_EQ(significant(std::numeric_limits<float>::max(), kMessageDigits), "3.40282e+38");
  EXPECT_EQ(significant(std::numeric_limits<double>::max(), kMessageDigits), "1.79769e+308");
  EXPECT_EQ(significant(-1e-5, kMessageDigits), "-1e-05");
}

TEST(FormatNumber, DigitsOutsideTheRangeAreClamped) {
  EXPECT_EQ(significant(123.0, 0), "1e+02");
  EXPECT_EQ(significant(123.0, -5), "1e+02");
  EXPECT_EQ(significant(0.1, 1000), printf_g(0.1, 40));
}

TEST(FormatNumber, AppendAddsToTheText) {
  std::string out = "[";
  qs::base::append_significant(out, 0.25, kFloatDigits);
  out += ", ";
  qs::base::append_significant(out, 1e-9, kFloatDigits);
  EXPECT_EQ(out, "[0.25, 1e-09");
}

// Random bit patterns cover every exponent, denormals included: %.9g agrees with printf (in the "C"
// locale, as a test process starts) and reads back to the same float; the shortest text reads back too
// and is never longer than printf's with the fewest digits that do (it may be the exact value instead:
// 29356738560 rather than 2.9356739e+10).
TEST(FormatNumber, RandomFloatsRoundTrip) {
  std::mt19937 rng(20);
  int checked = 0;
  for (int i = 0; i < 100000; ++i) {
    const float f = float_from_bits(static_cast<std::uint32_t>(rng()));
    if (!std::isfinite(f)) continue;
    ++checked;
    const std::string fixed = significant(f, kFloatDigits);
    ASSERT_EQ(fixed, printf_g(f, kFloatDigits)) << "bits " << bits_of(f);
    ASSERT_EQ(bits_of(std::strtof(fixed.c_str(), nullptr)), bits_of(f)) << fixed;
    const std::string s = shortest(f);
    ASSERT_EQ(bits_of(std::strtof(s.c_str(), nullptr)), bits_of(f)) << s;
    int fewest = 1;
    while (std::strtof(printf_g(f, fewest).c_str(), nullptr) != f) ++fewest;
    ASSERT_LE(s.size(), printf_g(f, fewest).size()) << s << " vs " << printf_g(f, fewest);
  }
  EXPECT_GT(checked, 99000);
}

TEST(FormatNumber, RandomDoublesRoundTrip) {
  std::mt19937_64 rng(20);
  for (int i = 0; i < 100000; ++i) {
    const double d = double_from_bits(rng());
    if (!std::isfinite(d)) continue;
    const std::string s = shortest(d);
    ASSERT_EQ(bits_of(std::strtod(s.c_str(), nullptr)), bits_of(d)) << s;
    ASSERT_LE(s.size(), printf_g(d, 17).size()) << s;
    ASSERT_EQ(significant(d, 17), printf_g(d, 17));
    ASSERT_EQ(significant(d, kMessageDigits), printf_g(d, kMessageDigits));
  }
}

// A locale that writes "0,5": an installed de_DE if there is one, else one made with localedef from its
// LC_NUMERIC alone into `dir` (LOCPATH points setlocale there). False when neither can be had.
bool use_comma_locale(const qs::test::ScratchDir& dir) {
  for (const char* name : {"de_DE.UTF-8", "de_DE.utf8", "fr_FR.UTF-8"})
    if (std::setlocale(LC_NUMERIC, name)) return true;
  const std::filesystem::path source = dir.write(
      "comma.src", "LC_NUMERIC\ndecimal_point \",\"\nthousands_sep \".\"\ngrouping 3;3\nEND LC_NUMERIC\n");
  // -c: the other categories are left undefined on purpose (localedef warns and exits 1, but writes).
  const std::string cmd = "localedef -c -i '" + source.string() + "' -f UTF-8 '" +
                          (dir.path() / "qs_comma.UTF-8").string() + "' >/dev/null 2>&1";
  if (std::system(cmd.c_str()) == -1) return false;
  ::setenv("LOCPATH", dir.path().c_str(), 1);
  return std::setlocale(LC_NUMERIC, "qs_comma.UTF-8") != nullptr;
}

TEST(FormatNumber, SameTextInACommaLocale) {
  const qs::test::ScratchDir dir("format_number_locale");
  if (!use_comma_locale(dir)) GTEST_SKIP() << "no locale with a decimal comma (no de_DE, no localedef)";
  EXPECT_EQ(printf_g(0.5, 6), "0,5");  // the locale is really in force: printf follows it
  EXPECT_EQ(significant(0.5, kMessageDigits), "0.5");
  EXPECT_EQ(significant(0.1f, kFloatDigits), "0.100000001");
  EXPECT_EQ(shortest(0.25f), "0.25");
  EXPECT_EQ(shortest(-1.5), "-1.5");
  std::setlocale(LC_NUMERIC, "C");
  ::unsetenv("LOCPATH");
}

}  // namespace
