// `animat summary RUN_DIR|GENOME ... [--csv OUT]`: one row per evolution run (or genome file):
// its champion assayed (engine/evaluation/assay.h) with the run's seed, generations, minutes and
// threads, as a Markdown table on standard output and optionally a CSV; the study table of
// docs/reproduction.md in one command.
#pragma once

#include <CLI/CLI.hpp>

namespace animat {

void add_summary_command(CLI::App& app);

}  // namespace animat
