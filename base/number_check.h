// The one check of the numbers people give (command-line flags, Python arguments, file values):
// first the text of the value (the command line's, or Python's str() of a number), which must
// be a finite decimal, a whole number in decimal digits, or one without a sign; then its range.
// The CLI and the Python module call these same functions, so both refuse a value with the same
// words.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace animat {

enum class NumberKind : std::uint8_t {
  kReal,      // a finite decimal: no nan, inf or hexadecimal
  kWhole,     // decimal digits with an optional '-', no leading zeros read as octal
  kUnsigned,  // decimal digits without a sign, at most 2^64 - 1
};

// What is wrong with `text` as a number of `kind`, or nullopt. Leading zeros are dropped from a
// whole number's text (CLI11 would read "010" as eight).
std::optional<std::string> number_text_problem(NumberKind kind, std::string& text);

// What is wrong with `v` (written `text`) against [lo, hi], or nullopt; bounds of +-1e300 stand
// for "none" and are not named.
std::optional<std::string> range_problem(double v, std::string_view text, double lo, double hi);

// One numeric option of a command: its name as a Python argument (the CLI flag is "--" and the
// name with dashes), what it holds and its range.
struct NumberOption {
  std::string_view name;
  NumberKind kind;
  double min, max;
};

// "--forage-tests" for forage_tests.
std::string flag_name(const NumberOption& o);

// What is wrong with `text` as a value of `o`: its text, then its range; nullopt when fine.
std::optional<std::string> option_problem(const NumberOption& o, std::string& text);

}  // namespace animat
