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

const CLI::Validator kFinite(
    [](std::string& s) -> std::string {
      char* end = nullptr;
      const double v = std::strtod(s.c_str(), &end);
      if (s.empty() || end != s.c_str() + s.size() || !std::isfinite(v))
        return "'" + s + "' is not a finite number";
      return {};
    },
    "", "finite");

const CLI::Validator kWhole(
    [](std::string& s) -> std::string {
      if (!all_digits(s, s.rfind('-', 0) == 0 ? 1 : 0))
        return "'" + s + "' is not a whole number in decimal digits";
      return {};
    },
    "", "whole");

const CLI::Validator kUnsigned(
    [](std::string& s) -> std::string {
      if (!all_digits(s, 0)) return "'" + s + "' is not a whole number of 0 or more";
      return {};
    },
    "", "unsigned");

}  // namespace

void check_numeric_options(CLI::App& app) {
  for (CLI::Option* opt : app.get_options()) {
    const std::string type = opt->get_type_name();
    if (type.find("FLOAT") != std::string::npos)
      opt->check(kFinite);
    else if (type.find("UINT") != std::string::npos)
      opt->check(kUnsigned);
    else if (type.find("INT") != std::string::npos)
      opt->check(kWhole);
  }
  for (CLI::App* sub : app.get_subcommands({})) check_numeric_options(*sub);
}

}  // namespace animat
