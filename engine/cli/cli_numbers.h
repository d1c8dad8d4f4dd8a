// Numbers on the command line are read as CLI11 reads them (strtold, strtoull), which takes
// "nan", "inf" and "-1" for an unsigned option (wrapping to 2^64 - 1), and "010" as octal. These
// checks refuse that before any work: finite decimals only, no sign on unsigned options. Output
// paths (--out, --csv, --svg, --html, --trajectories, --resume) may not be empty.
#pragma once

#include <CLI/CLI.hpp>

#include "base/number_check.h"

namespace animat {

// The check of an option that the Python module shares (base/number_check.h): its text and its
// range, in the words both give. `o` must outlive the app.
CLI::Validator option_check(const NumberOption& o);

// Adds the checks to every numeric option of `app` and of its subcommands.
void check_numeric_options(CLI::App& app);

}  // namespace animat
