// build/animat: the command-line entry point. Bad input of any kind ends with one line on
// stderr and exit code 2; no exception leaves main. An evolve stopped by SIGINT or SIGTERM
// ends with a line saying what was saved, and exit code 128 + the signal (under mpirun on every
// rank, the others silent).
#include <CLI/CLI.hpp>

#include <fmt/format.h>

#include "base/input_error.h"
#include "engine/cli/cli_analyze.h"
#include "engine/cli/cli_assay.h"
#include "engine/cli/cli_bench.h"
#include "engine/cli/cli_config.h"
#include "engine/cli/cli_crossval.h"
#include "engine/cli/cli_evolve.h"
#include "engine/cli/cli_genome.h"
#include "engine/cli/cli_mpi.h"
#include "engine/cli/cli_plot.h"
#include "engine/cli/cli_plugins.h"
#include "engine/cli/cli_replay.h"
#include "engine/evolution/evolution_run.h"

namespace {

// On rank 0 of a run under mpirun the other ranks wait for it: an error ends them all.
int ended(int code) {
  if (animat::mpi::size() > 1 && code != 0) animat::mpi::abort(code);
  return code;
}

}  // namespace

int main(int argc, char** argv) {
  const animat::mpi::Session mpi(&argc, &argv);
  CLI::App app{"animat: soft-bodied animats grown and driven by a gene regulatory network"};
  app.require_subcommand(1);
  animat::add_genome_command(app);
  animat::add_plugins_commands(app);
  animat::add_bench_commands(app);
  animat::add_config_commands(app);
  animat::add_crossval_command(app);
  animat::add_evolve_command(app, argc > 0 ? argv[0] : "animat");
  animat::add_replay_command(app);
  animat::add_analyze_command(app);
  animat::add_assay_command(app);
  animat::add_plot_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    fmt::print(stderr, "animat: {}\n", e.what());
    return ended(2);
  } catch (const animat::InputError& e) {
    fmt::print(stderr, "animat: {}\n", e.what());
    return ended(2);
  } catch (const animat::Interrupted& e) {
    if (e.dir().empty())
      fmt::print(stderr, "animat: {}\n", e.what());
    else
      fmt::print(stderr, "animat: {}; continue with: {} evolve --resume {}\n", e.what(), argv[0],
                 e.dir().string());
    // No abort: rank 0 has ended its workers with this code; under --runs each rank stops alone.
    return 128 + e.signal();
  } catch (const animat::mpi::Ended& e) {
    return e.code;
  } catch (const std::exception& e) {
    fmt::print(stderr, "animat: {}\n", e.what());
    return ended(2);
  } catch (...) {
    fmt::print(stderr, "animat: stopped by an unknown error\n");
    return ended(2);
  }
  return 0;
}
