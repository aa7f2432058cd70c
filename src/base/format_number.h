// Numbers as text, the one way every file, JSON output and message writes them: std::to_chars, so the
// text is the same in every locale (snprintf follows LC_NUMERIC and would write "0,5", invalid JSON, in
// a process that has called setlocale(LC_ALL, "") for a German user).
#pragma once

#include <string>

namespace qs::base {

// Significant digits that make every float read back bit-identical (FLT_DECIMAL_DIG). %.9g is the
// contract of `pose`, of keyframes files and of the JSON reports: fixed width, so columns of numbers
// compare by eye, and a float printed as a double gives the float's own digits.
inline constexpr int kFloatDigits = 9;
// Digits for a value inside a message: enough to see how far off it is, without float noise
// ("1.002", not "1.00199997"); %.6g, printf's default.
inline constexpr int kMessageDigits = 6;

// The shortest text that reads back to exactly `v`: "0.1", "30", "1e-07", "-0", "inf", "-nan".
std::string shortest(float v);
std::string shortest(double v);

// printf's %.<digits>g in the "C" locale: `digits` significant digits (1 to 40; clamped), trailing zeros
// dropped, the exponent form below 1e-4 and from 1e<digits> on: "0.100000001", "1e+10", "1.5e-05".
std::string significant(double v, int digits);
// The same, appended to `out` (for writers that build a long text).
void append_significant(std::string& out, double v, int digits);

}  // namespace qs::base
