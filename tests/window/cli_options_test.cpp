// The one check every numeric CLI option goes through (app/core/cli_options.h), used the way the
// commands use it: through CLI11's parser.
#include <regex>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "app/core/cli_options.h"

namespace {

using qs::app::number_check;
using qs::app::NumberKind;

// Parses "--x VALUE"; returns CLI11's error text, "" when accepted.
std::string parse_error(CLI::Validator check, const std::string& value, double* out = nullptr) {
  CLI::App app;
  double v = 0.0;
  app.add_option("--x", v)->check(std::move(check));
  std::vector<std::string> args = {value, "--x"};  // CLI11 takes the arguments in reverse
  try {
    app.parse(args);
  } catch (const CLI::ParseError& e) {
    return e.what();
  }
  if (out) *out = v;
  return "";
}

TEST(NumberCheck, RefusesNanAndInfinityInWords) {
  for (const char* bad : {"nan", "NaN", "-nan", "inf", "-inf", "infinity", "1e999", "-1e999"}) {
    const std::string e = parse_error(number_check(1, 10000, NumberKind::Real, "FPS"), bad);
    EXPECT_EQ(e, "--x: expected a finite number from 1 to 10000, got '" + std::string(bad) + "'");
  }
}

TEST(NumberCheck, NeverPrintsAHugeBound) {
  const std::regex long_number("[0-9]{12,}");
  const std::string seconds = parse_error(qs::app::seconds_check(), "nan");
  EXPECT_EQ(seconds, "--x: expected a finite number of magnitude at most 3.40282e+38, got 'nan'");
  const std::string device = parse_error(number_check(0, 2147483647, NumberKind::Integer, "N"), "-1");
  EXPECT_EQ(device, "--x: expected a whole number >= 0, got '-1' (out of range)");
  // A finite number past the float range is out of range, not "not finite".
  const std::string big = parse_error(qs::app::seconds_check(), "1e40");
  EXPECT_EQ(big, "--x: expected a finite number of magnitude at most 3.40282e+38, got '1e40' (out of range)");
  EXPECT_FALSE(std::regex_search(seconds + device + big, long_number));
}

TEST(NumberCheck, ChecksTheRangeAtAndJustBeyondItsEnds) {
  const auto fps = [] { return number_check(1, 10000, NumberKind::Real, "FPS"); };
  double v = 0.0;
  EXPECT_EQ(parse_error(fps(), "1", &v), "");
  EXPECT_EQ(v, 1.0);
  EXPECT_EQ(parse_error(fps(), "10000", &v), "");
  EXPECT_EQ(v, 10000.0);
  EXPECT_NE(parse_error(fps(), "0.999"), "");
  EXPECT_NE(parse_error(fps(), "10000.001"), "");
}

TEST(NumberCheck, IntegersMustBeWhole) {
  const auto frames = [] { return number_check(0, 10000, NumberKind::Integer, "N"); };
  EXPECT_EQ(parse_error(frames(), "10"), "");
  EXPECT_EQ(parse_error(frames(), "1.5"), "--x: expected a whole number from 0 to 10000, got '1.5'");
  EXPECT_NE(parse_error(frames(), "nan"), "");
  EXPECT_NE(parse_error(frames(), "99999999999999999999"), "");
}

TEST(NumberCheck, RefusesTextThatIsNotOneNumber) {
  for (const char* bad : {"", "abc", "1x", "1 2", "--"}) {
    EXPECT_NE(parse_error(qs::app::seconds_check(), bad), "") << "'" << bad << "'";
  }
  EXPECT_EQ(parse_error(qs::app::seconds_check(), "-2.5"), "");
}

}  // namespace
