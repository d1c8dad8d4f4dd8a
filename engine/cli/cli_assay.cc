#include "engine/cli/cli_assay.h"

#include <omp.h>

#include <filesystem>
#include <memory>

#include <fmt/format.h>

#include "base/atomic_file.h"
#include "base/input_error.h"
#include "base/provenance.h"
#include "engine/cli/cli_champion.h"
#include "engine/cli/cli_numbers.h"
#include "engine/evaluation/assay.h"
#include "engine/evaluation/command_options.h"
#include "engine/view/trajectory_svg.h"

namespace animat {
namespace {

struct AssayOptions {
  ChampionOptions champion;
  AssayParams assay;
  std::string csv;
  std::string trajectories;
  int threads = 0;
};

void run_assay_command(const AssayOptions& o) {
  check_output_file(o.csv);
  check_output_files(o.trajectories, {"left_signal.svg", "left_blind.svg", "right_signal.svg",
                                      "right_blind.svg", "trajectories.svg"});
  if (!o.csv.empty() && !o.trajectories.empty() &&
      std::filesystem::weakly_canonical(o.csv) == std::filesystem::weakly_canonical(o.trajectories))
    throw InputError(fmt::format("--csv {} and --trajectories {}: one path for a file and a folder",
                                 o.csv, o.trajectories));
  if (o.threads > 0) omp_set_num_threads(o.threads);
  const Champion c = load_champion(o.champion);
  const Assay a =
      run_assay(c.genome, c.experiment, champion_components(c.experiment), c.eval_seed, o.assay);
  fmt::print("{} under {} (evaluation seed {})\n", o.champion.genome, c.experiment.name,
             c.eval_seed);
  fmt::print("{}", assay_report(a, o.assay));
  if (c.recorded_fitness && a.evaluation.viable)
    fmt::print("{} fitness\n", recorded_fitness_note(*c.recorded_fitness, a.evaluation.fitness));
  if (!o.csv.empty()) {
    write_file_atomic(o.csv,
                      csv_with_provenance(assay_csv(a), {omp_get_max_threads(), 0,
                                                         c.experiment.model.physics.batch_lanes}));
    fmt::print("wrote {} ({} placements)\n", o.csv, a.placements.size());
  }
  if (!o.trajectories.empty() && a.placements.size() >= 2) {
    create_output_dir(o.trajectories);
    const std::filesystem::path dir = o.trajectories;
    // Placement 0 is the first on the left, 1 the first on the right.
    const TrajectoryRun runs[] = {{&a, 0, true}, {&a, 0, false}, {&a, 1, true}, {&a, 1, false}};
    const char* names[] = {"left_signal.svg", "left_blind.svg", "right_signal.svg",
                           "right_blind.svg"};
    for (int k = 0; k < 4; ++k)
      write_file_atomic(dir / names[k], trajectory_svg(std::span(runs + k, 1)));
    write_file_atomic(
        dir / "trajectories.svg",
        trajectory_svg(runs, 360, o.champion.genome + ": first left and right placements"));
    fmt::print("wrote {}/{{left,right}}_{{signal,blind}}.svg and trajectories.svg\n",
               o.trajectories);
  }
}

}  // namespace

void add_assay_command(CLI::App& app) {
  auto o = std::make_shared<AssayOptions>();
  CLI::App* cmd = app.add_subcommand(
      "assay",
      "Chemotaxis assay of a genome: score card, held-out placements with and without the food "
      "signal, foraging, verdict");
  add_champion_options(*cmd, o->champion);
  cmd->add_option(flag_name(options::kPlacements), o->assay.placements,
                  "held-out food placements, half left and half right (default 40)")
      ->transform(option_check(options::kPlacements));
  cmd->add_option("--seed", o->assay.seed, "seed of the held-out placements (default 1)");
  cmd->add_option("--csv", o->csv, "write one row per placement here");
  cmd->add_option("--trajectories", o->trajectories,
                  "write pictures of the first left and right placements' runs, with the signal "
                  "and blind, into this folder");
  cmd->add_option(flag_name(options::kMinReach), o->assay.min_reach,
                  "chemotactic: reach rate with the signal on each side at least this (default "
                  "0.5)")
      ->transform(option_check(options::kMinReach));
  cmd->add_option(flag_name(options::kMinAdvantage), o->assay.min_advantage,
                  "and at least this above the blind rate (default 0.25)")
      ->transform(option_check(options::kMinAdvantage));
  cmd->add_option(flag_name(options::kMinTravel), o->assay.min_travel,
                  "and a median centre-of-mass travel on the placements reached with the signal "
                  "of at least this many body lengths (default 1)")
      ->transform(option_check(options::kMinTravel));
  cmd->add_option(flag_name(options::kMinLengths), o->assay.min_lengths,
                  "food placed at least this many body lengths from the centre of mass (default 2)")
      ->transform(option_check(options::kMinLengths));
  cmd->add_option(flag_name(options::kMaxLengths), o->assay.max_lengths,
                  "and at most this many (default 4)")
      ->transform(option_check(options::kMaxLengths));
  cmd->add_flag("--experiment-geometry", o->assay.experiment_geometry,
                "place food as the experiment's tests.food_distance_* and food_angle_* do, "
                "instead of in body lengths 30-90 degrees off the main axis");
  cmd->add_option(flag_name(options::kForageTests), o->assay.forage_tests,
                  "the foraging run lasts this many food tests (default 4)")
      ->transform(option_check(options::kForageTests));
  cmd->add_option(flag_name(options::kThreads), o->threads, "worker threads (default: all cores)")
      ->transform(option_check(options::kThreads));
  cmd->callback([o] {
    if (const auto bad = options::assay_params_problem(o->assay, flag_name)) throw InputError(*bad);
    if (!o->trajectories.empty()) o->assay.kept_paths = 2;
    run_assay_command(*o);
  });
}

}  // namespace animat
