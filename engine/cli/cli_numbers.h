// Numbers on the command line are read as CLI11 reads them (strtold, strtoull), which takes
// "nan", "inf" and "-1" for an unsigned option (wrapping to 2^64 - 1), and "010" as octal. These
// checks refuse that before any work: finite decimals only, no sign on unsigned options. Output
// paths (--out, --csv, --svg, --html, --trajectories, --resume) may not be empty.
#pragma once

#include <CLI/CLI.hpp>

namespace animat {

// Adds the checks to every numeric option of `app` and of its subcommands.
void check_numeric_options(CLI::App& app);

}  // namespace animat
