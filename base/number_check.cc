#include "base/number_check.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>

#include <fmt/format.h>

#include "base/yaml_reader.h"

namespace animat {
namespace {

bool all_digits(const std::string& s, std::size_t from) {
  if (from >= s.size()) return false;
  return std::all_of(s.begin() + static_cast<std::ptrdiff_t>(from), s.end(),
                     [](char c) { return std::isdigit(static_cast<unsigned char>(c)); });
}

void drop_leading_zeros(std::string& s, std::size_t from) {
  const std::size_t first = s.find_first_not_of('0', from);
  s.erase(from, (first == std::string::npos ? s.size() - 1 : first) - from);
}

}  // namespace

std::optional<std::string> number_text_problem(NumberKind kind, std::string& s) {
  switch (kind) {
    case NumberKind::kReal: {
      char* end = nullptr;
      const bool decimal = s.find_first_not_of("+-0123456789.eE") == std::string::npos;
      const double v = std::strtod(s.c_str(), &end);
      if (s.empty() || !decimal || end != s.c_str() + s.size() || !std::isfinite(v))
        return "'" + s + "' is not a finite decimal number";
      return std::nullopt;
    }
    case NumberKind::kWhole: {
      const std::size_t from = s.rfind('-', 0) == 0 ? 1 : 0;
      if (!all_digits(s, from)) return "'" + s + "' is not a whole number in decimal digits";
      drop_leading_zeros(s, from);
      if (s.size() - from > 19) return "'" + s + "' is out of range";
      return std::nullopt;
    }
    case NumberKind::kUnsigned:
      if (!all_digits(s, 0)) return "'" + s + "' is not a whole number of 0 or more";
      drop_leading_zeros(s, 0);
      // strtoull clamps what is past 2^64 - 1 to it: refused here instead.
      if (s.size() > 20 || (s.size() == 20 && s > "18446744073709551615"))
        return "'" + s + "' is above 2^64 - 1";
      return std::nullopt;
  }
  return std::nullopt;
}

std::optional<std::string> range_problem(double v, std::string_view text, double lo, double hi) {
  if (v >= lo && v <= hi) return std::nullopt;
  if (hi >= 1e300 && v < lo)
    return fmt::format("{} is below the minimum {}", text, shortest_double(lo));
  if (lo <= -1e300 && v > hi)
    return fmt::format("{} is above the maximum {}", text, shortest_double(hi));
  return fmt::format("{} is outside [{}, {}]", text, shortest_double(lo), shortest_double(hi));
}

std::string flag_name(const NumberOption& o) {
  std::string flag = "--" + std::string(o.name);
  std::replace(flag.begin(), flag.end(), '_', '-');
  return flag;
}

std::optional<std::string> option_problem(const NumberOption& o, std::string& text) {
  if (auto bad = number_text_problem(o.kind, text)) return bad;
  // Unsigned options span all 64 bits: their text check is their range.
  if (o.kind == NumberKind::kUnsigned) return std::nullopt;
  return range_problem(std::strtod(text.c_str(), nullptr), text, o.min, o.max);
}

}  // namespace animat
