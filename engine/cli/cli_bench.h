// `animat bench stability ...`: the stability study of engine/studies/stability_study.h as a
// command.
#pragma once

#include <CLI/CLI.hpp>

namespace animat {

void add_bench_commands(CLI::App& app);

}  // namespace animat
