// `animat evolve [FILE] [--out DIR] [--threads N] [--seed S] [--generations G] [--resume DIR]
// [--force] [--runs N | --run-index I] [--set KEY=VALUE]...`: the main job. With no FILE it
// runs the embedded default experiment (experiments/quick.yaml).
#pragma once

#include <CLI/CLI.hpp>
#include <string>

namespace animat {

// `program`: argv[0], so that the commands it suggests read as the user would type them.
void add_evolve_command(CLI::App& app, std::string program);

}  // namespace animat
