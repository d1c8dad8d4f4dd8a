#include "engine/cli/cli_numbers.h"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <string>

namespace animat {
namespace {

bool all_digits(const std::string& s, std::size_t from) {
  if (from >= s.size()) return false;
  for (std::size_t i = from; i < s.size(); ++i)
    if (!std::isdigit(static_cast<unsigned char>(s[i]))) return false;
  return true;
}

// CLI11 reads integers with base 0: "010" would be eight.
void drop_leading_zeros(std::string& s, std::size_t from) {
  const std::size_t first = s.find_first_not_of('0', from);
  s.erase(from, (first == std::string::npos ? s.size() - 1 : first) - from);
}

const CLI::Validator kFinite(
    [](std::string& s) -> std::string {
      char* end = nullptr;
      const bool decimal = s.find_first_not_of("+-0123456789.eE") == std::string::npos;
      const double v = std::strtod(s.c_str(), &end);
      if (s.empty() || !decimal || end != s.c_str() + s.size() || !std::isfinite(v))
        return "'" + s + "' is not a finite decimal number";
      return {};
    },
    "", "finite");

const CLI::Validator kWhole(
    [](std::string& s) -> std::string {
      const std::size_t from = s.rfind('-', 0) == 0 ? 1 : 0;
      if (!all_digits(s, from)) return "'" + s + "' is not a whole number in decimal digits";
      drop_leading_zeros(s, from);
      if (s.size() - from > 19) return "'" + s + "' is out of range";
      return {};
    },
    "", "whole");

const CLI::Validator kUnsigned(
    [](std::string& s) -> std::string {
      if (!all_digits(s, 0)) return "'" + s + "' is not a whole number of 0 or more";
      drop_leading_zeros(s, 0);
      // strtoull clamps what is past 2^64 - 1 to it: refused here instead.
      if (s.size() > 20 || (s.size() == 20 && s > "18446744073709551615"))
        return "'" + s + "' is above 2^64 - 1";
      return {};
    },
    "", "unsigned");

// An output path given empty would be taken as "no output" (or the default folder) and the
// command would end 0 having written nothing where it was asked to.
const CLI::Validator kPath(
    [](std::string& s) -> std::string { return s.empty() ? "an empty path" : std::string(); }, "",
    "path");

bool is_output_option(const CLI::Option& opt) {
  for (const std::string& name : opt.get_lnames())
    if (name == "out" || name == "csv" || name == "svg" || name == "html" ||
        name == "trajectories" || name == "resume")
      return true;
  return false;
}

}  // namespace

void check_numeric_options(CLI::App& app) {
  for (CLI::Option* opt : app.get_options()) {
    const std::string type = opt->get_type_name();
    if (is_output_option(*opt)) opt->check(kPath);
    if (type.find("FLOAT") != std::string::npos)
      opt->check(kFinite);
    else if (type.find("UINT") != std::string::npos)
      opt->transform(kUnsigned);
    else if (type.find("INT") != std::string::npos)
      opt->transform(kWhole);
  }
  for (CLI::App* sub : app.get_subcommands({})) check_numeric_options(*sub);
}

}  // namespace animat
