// Numbers as text: in CSV files at full precision (17 significant digits, read back bit for bit
// with float_precision="round_trip"), and for people at a fixed number of decimals unless that
// would run to many digits (a fitness of 1e299), when the shortest text that reads back exactly.
#pragma once

#include <cmath>
#include <string>

#include <fmt/format.h>

namespace animat {

inline std::string csv_number(double v) {
  return fmt::format("{:.17g}", v);
}

inline std::string display_number(double v, int decimals) {
  if (std::isfinite(v) && std::abs(v) >= 1e9) return fmt::format("{}", v);
  return fmt::format("{:.{}f}", v, decimals);
}

}  // namespace animat
