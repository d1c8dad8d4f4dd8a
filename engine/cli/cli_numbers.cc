#include "engine/cli/cli_numbers.h"

#include <string>

#include <fmt/format.h>

#include "base/number_check.h"

namespace animat {
namespace {

CLI::Validator text_check(animat::NumberKind kind, const char* name) {
  return CLI::Validator(
      [kind](std::string& s) { return animat::number_text_problem(kind, s).value_or(""); }, "",
      name);
}

const CLI::Validator kFinite = text_check(animat::NumberKind::kReal, "finite");
const CLI::Validator kWhole = text_check(animat::NumberKind::kWhole, "whole");
const CLI::Validator kUnsigned = text_check(animat::NumberKind::kUnsigned, "unsigned");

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

CLI::Validator option_check(const NumberOption& o) {
  // The help says the range as CLI::Range would ("INT in [1 - 4096]").
  const std::string range =
      o.kind == NumberKind::kUnsigned
          ? ""
          : fmt::format("{} in [{} - {}]", o.kind == NumberKind::kReal ? "FLOAT" : "INT", o.min,
                        o.max);
  return CLI::Validator([&o](std::string& s) { return option_problem(o, s).value_or(""); }, range,
                        std::string(o.name));
}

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
