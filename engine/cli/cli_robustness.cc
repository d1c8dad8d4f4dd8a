#include "engine/cli/cli_robustness.h"

#include <omp.h>

#include <memory>

#include <fmt/format.h>

#include "base/atomic_file.h"
#include "base/input_error.h"
#include "base/provenance.h"
#include "engine/cli/cli_champion.h"
#include "engine/cli/cli_numbers.h"
#include "engine/evaluation/command_options.h"
#include "engine/studies/robustness.h"

namespace animat {
namespace {

struct RobustnessOptions {
  ChampionOptions champion;
  AssayParams assay;
  std::string sweep;  // KEY=V1,V2,...
  int draws = 5;
  std::string csv, svg;
  int threads = 0;
};

void run_robustness_command(const RobustnessOptions& o) {
  check_output_file(o.csv);
  check_output_file(o.svg);
  if (!o.csv.empty() && o.csv == o.svg)
    throw InputError(fmt::format("--csv and --svg name one file: {}", o.csv));
  if (o.threads > 0) omp_set_num_threads(o.threads);
  const Champion c = load_champion(o.champion);
  const RobustnessParams r = parse_sweep(o.sweep, o.draws, "--sweep");
  check_robustness_params(c.experiment, r);
  const Robustness s = run_robustness(c.genome, c.experiment, champion_components(c.experiment),
                                      c.eval_seed, o.assay, r);
  fmt::print("{} under {}: the assay ({} placements, seed {}) at each size\n", o.champion.genome,
             c.experiment.name, o.assay.placements, o.assay.seed);
  fmt::print("{}", robustness_table(s));
  const RunContext p{omp_get_max_threads(), 0, c.experiment.model.physics.batch_lanes};
  if (!o.csv.empty()) {
    write_file_atomic(o.csv, csv_with_provenance(robustness_csv(s), p));
    fmt::print("wrote {}\n", o.csv);
  }
  if (!o.svg.empty()) {
    write_file_atomic(o.svg, robustness_svg(s, o.champion.genome));
    fmt::print("wrote {}\n", o.svg);
  }
}

}  // namespace

void add_robustness_command(CLI::App& app) {
  auto o = std::make_shared<RobustnessOptions>();
  CLI::App* cmd = app.add_subcommand(
      "robustness",
      "The assay of a genome at each size of a perturbation (--sweep "
      "perturbation.broken_springs=0,1,2,4), several draws per size: reach with the signal, "
      "blind, and the turn");
  add_champion_options(*cmd, o->champion);
  cmd->add_option("--sweep", o->sweep,
                  "KEY=V1,V2,...: the experiment key swept and its sizes (numbers, or "
                  "true/false)")
      ->required();
  cmd->add_option(flag_name(options::kDraws), o->draws,
                  "draws per size, each with perturbation.seed one more than the last (default "
                  "5)")
      ->transform(option_check(options::kDraws));
  cmd->add_option(flag_name(options::kPlacements), o->assay.placements,
                  "held-out food placements of each assay, half left and half right (default 40)")
      ->transform(option_check(options::kPlacements));
  cmd->add_option("--seed", o->assay.seed, "seed of the held-out placements (default 1)");
  cmd->add_option("--csv", o->csv, "write one row per size and draw here");
  cmd->add_option("--svg", o->svg, "write the curves here");
  cmd->add_option(flag_name(options::kThreads), o->threads, "worker threads (default: all cores)")
      ->transform(option_check(options::kThreads));
  cmd->callback([o] {
    if (const auto bad = options::assay_params_problem(o->assay, flag_name)) throw InputError(*bad);
    run_robustness_command(*o);
  });
}

}  // namespace animat
