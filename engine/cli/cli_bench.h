// `animat bench stability | precision | evolution`: the stability and precision studies of
// engine/studies/ as commands, and the GA's evaluations per second from a run's checkpoint.
#pragma once

#include <CLI/CLI.hpp>

namespace animat {

void add_bench_commands(CLI::App& app);

}  // namespace animat
