#include "engine/cli/cli_bench.h"

#include <omp.h>

#include <chrono>
#include <filesystem>
#include <limits>

#include <fmt/format.h>

#include "base/atomic_file.h"
#include "base/input_error.h"
#include "base/provenance.h"
#include "base/statistics.h"
#include "engine/cli/cli_numbers.h"
#include "engine/cli/cli_plugins.h"
#include "engine/evaluation/command_options.h"
#include "engine/evolution/evolution_checkpoint.h"
#include "engine/evolution/evolution_run.h"
#include "engine/studies/precision_study.h"
#include "engine/studies/stability_study.h"

namespace animat {
namespace {

// A scene named relative to the working folder, else to the source tree this binary was built
// from (the defaults name the shipped scenes, which live there), so that the studies run from
// any folder.
std::filesystem::path shipped_or_given(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path in_source = fs::path(ANIMAT_SOURCE_DIR) / path;
  if (!fs::exists(path, ec) && fs::path(path).is_relative() && fs::is_regular_file(in_source, ec))
    return in_source;
  return path;
}

Experiment read_scene(const std::string& path) {
  return read_experiment_file(shipped_or_given(path));
}

struct StabilityOptions {
  std::string adult = "experiments/crossval_pulsating.yaml";
  std::string embryo = "experiments/crossval_embryo.yaml";
  std::string csv;
  bool quick = false;
  int genomes = 10000;
  int box2d_genomes = 10000;
};

void run_stability(const StabilityOptions& o) {
  check_output_file(o.csv);
  Experiment adult = read_scene(o.adult);
  Experiment embryo = read_scene(o.embryo);
  check_plugin_names(adult);
  check_plugin_names(embryo);
  StabilityGrid grid;
  int genomes = o.genomes, box2d_genomes = o.box2d_genomes;
  if (o.quick) {
    grid.stiffness = {1, 100};
    grid.substeps = {1, 4, 16};
    grid.steps = 100;
    grid.seeds = 1;
    genomes = std::min(genomes, 20);
    box2d_genomes = std::min(box2d_genomes, 20);
    embryo.model.development.steps = 200;
    embryo.model.tests.locomotion_steps = 200;
  }
  const std::vector<StabilityRow> rows =
      run_stability_grid(adult, embryo, grid, plugins_for(adult));
  fmt::print("Stability grid ({} steps a run, {} perturbed starts; adult: {}, embryo: {}):\n{}\n",
             grid.steps, grid.seeds, o.adult, o.embryo, stability_summary(rows));
  const auto g = run_genome_stability(embryo, {"native", "box2d"}, {genomes, box2d_genomes},
                                      plugins_for(embryo));
  fmt::print("Random genomes through development and test 1 ({}):\n{}", o.embryo,
             genome_stability_report(g));
  if (!o.csv.empty())
    write_file_atomic(o.csv, csv_with_provenance(stability_csv(rows), {omp_get_max_threads()}));
}

struct PrecisionOptions {
  std::string scene = "experiments/crossval_pulsating.yaml";
  std::string csv, svg;
  bool quick = false;
  int horizon = 100;
  std::string genome_scene = "experiments/crossval_embryo.yaml";
  int genomes = 20;
};

void run_precision(const PrecisionOptions& o) {
  check_output_file(o.csv);
  check_output_file(o.svg);
  const Experiment e = read_scene(o.scene);
  check_plugin_names(e);
  PrecisionParams p;
  p.horizon = o.horizon;
  p.methods = default_precision_methods(o.quick);
  if (o.quick) p.reference_substeps = 256, p.repeats = 1;
  const PrecisionStudy s = run_precision_study(e, p, plugins_for(e));
  fmt::print("{}", precision_summary(s));
  if (!o.csv.empty())
    write_file_atomic(o.csv, csv_with_provenance(precision_csv(s), {omp_get_max_threads()}));
  if (!o.svg.empty())
    write_file_atomic(o.svg, precision_svg(s, fmt::format("work-precision, scene {}", e.name)));
  if (o.genomes == 0) return;
  Experiment ge = read_scene(o.genome_scene);
  check_plugin_names(ge);
  std::vector<PrecisionMethod> methods{{"native", Integrator::kSemiImplicitEuler, 2},
                                       {"native", Integrator::kSemiImplicitEuler, 4},
                                       {"native", Integrator::kSemiImplicitEuler, 16},
                                       {"native", Integrator::kVelocityVerlet, 16},
                                       {"native", Integrator::kRk4, 8},
                                       {"box2d", Integrator::kSemiImplicitEuler, 16}};
  PrecisionMethod reference{"native", Integrator::kRk4, 32};
  if (o.quick) {
    ge.model.development.steps = 300;
    ge.model.tests.locomotion_steps = 300;
    ge.model.tests.settle_steps = 20;
    methods.resize(2);
    reference.substeps = 8;
  }
  fmt::print("\n{}", genome_precision_report(
                         run_genome_precision(ge, o.quick ? std::min(o.genomes, 3) : o.genomes,
                                              methods, reference, plugins_for(ge))));
}

struct EvolutionBenchOptions {
  std::string checkpoint = "bench/data/chemotaxis_seed1/checkpoint_000250.yaml";
  std::string experiment;  // default: experiment.yaml beside the checkpoint, as in a run directory
  int generations = 10;
  int threads = 1;
  int repeat = 1;
  std::vector<std::string> set;
};

// Generations of the GA resumed from a checkpoint, in memory (nothing is written): each repeat
// starts again from the checkpoint, so every repeat evaluates the same offspring.
void run_evolution_bench(const EvolutionBenchOptions& o) {
  namespace fs = std::filesystem;
  const fs::path file = shipped_or_given(o.checkpoint);
  const fs::path experiment_file = o.experiment.empty() ? file.parent_path() / "experiment.yaml"
                                                        : shipped_or_given(o.experiment);
  Experiment e = read_experiment_file(experiment_file);
  const std::string experiment_text = read_file(experiment_file, kMaxExperimentBytes);
  // A checkpoint carries its state, not its experiment: both must be of the same run.
  Checkpoint c = parse_checkpoint(read_file(file), file.string());
  if (c.experiment_hash != experiment_hash(e) && c.experiment_hash != content_hash(experiment_text))
    throw InputError(fmt::format("{}: written under another experiment than {}", file.string(),
                                 experiment_file.string()));
  apply_overrides(e, o.set);
  // Only when the GA stops changes: the run goes on for the generations timed, whatever its end.
  e.ga.max_generations = c.state.generation + o.generations;
  e.ga.plateau_generations = std::numeric_limits<int>::max();
  check_checkpoint(c, e, file.string());
  check_plugin_names(e);
  omp_set_num_threads(o.threads);
  const Evolution evolution(e, plugins_for(e));
  fmt::print("bench evolution: {} (generation {}, {} individuals), {} generation{}, {} thread{}\n",
             file.string(), c.state.generation, c.state.population.size(), o.generations,
             o.generations > 1 ? "s" : "", o.threads, o.threads > 1 ? "s" : "");
  std::vector<double> rates;
  for (int r = 0; r < o.repeat; ++r) {
    EvolutionState s = c.state;
    s.finished = false;
    s.stop_reason.clear();
    long long evaluations = 0;
    int done = 0;
    const auto begin = std::chrono::steady_clock::now();
    for (; done < o.generations && !s.finished; ++done)
      evaluations += evolution.next(s).evaluations;
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    const double rate = evaluations / seconds;
    rates.push_back(rate);
    fmt::print(
        "repeat {}: {} evaluations in {} generation{}, {:.2f} s: {:.2f} evaluations/s, {:.2f} "
        "per thread{}\n",
        r + 1, evaluations, done, done > 1 ? "s" : "", seconds, rate, rate / o.threads,
        s.finished && done < o.generations ? fmt::format(" ({})", s.stop_reason) : "");
  }
  const double m = median(rates);
  fmt::print("median of {}: {:.2f} evaluations/s per thread, {:.2f} in total ({} thread{})\n",
             o.repeat, m / o.threads, m, o.threads, o.threads > 1 ? "s" : "");
}

}  // namespace

void add_bench_commands(CLI::App& app) {
  CLI::App* bench = app.add_subcommand("bench", "Measured studies of the solvers");
  bench->require_subcommand(1);
  auto o = std::make_shared<StabilityOptions>();
  CLI::App* st = bench->add_subcommand(
      "stability", "Stiffness x step x backend x integrator grid, and random genomes");
  st->add_option("--csv", o->csv, "write the grid, one row per cell");
  st->add_flag("--quick", o->quick, "a small grid and 20 genomes (CI)");
  st->add_option("--genomes", o->genomes, "random genomes on the native backend")
      ->capture_default_str()
      ->check(CLI::Range(0, 1000000));
  st->add_option("--box2d-genomes", o->box2d_genomes,
                 "random genomes on Box2D (about 17x the cost of native per genome)")
      ->capture_default_str()
      ->check(CLI::Range(0, 1000000));
  st->add_option("--adult", o->adult, "actuated adult scene")
      ->capture_default_str()
      ->check(CLI::ExistingFile);
  st->add_option("--embryo", o->embryo, "developing scene (and the genome test's settings)")
      ->capture_default_str()
      ->check(CLI::ExistingFile);
  add_allow_plugin_dirs_flag(*st);
  st->callback([o] { run_stability(*o); });

  auto po = std::make_shared<PrecisionOptions>();
  CLI::App* pr = bench->add_subcommand(
      "precision", "Cost per step against error, per backend x integrator x sub-steps");
  pr->add_option("--csv", po->csv, "write one row per method");
  pr->add_option("--svg", po->svg, "write a log-log plot of error against cost");
  pr->add_flag("--quick", po->quick, "four methods, one repeat (CI)");
  pr->add_option("--horizon", po->horizon, "steps simulated before the comparison")
      ->capture_default_str()
      ->check(CLI::Range(1, 100000));
  pr->add_option("--scene", po->scene, "the scene")
      ->capture_default_str()
      ->check(CLI::ExistingFile);
  pr->add_option("--genomes", po->genomes,
                 "viable random genomes for the long-horizon test-1 comparison (0: skip)")
      ->capture_default_str()
      ->check(CLI::Range(0, 100000));
  pr->add_option("--genome-scene", po->genome_scene, "their experiment (development, test 1)")
      ->capture_default_str()
      ->check(CLI::ExistingFile);
  add_allow_plugin_dirs_flag(*pr);
  pr->callback([po] { run_precision(*po); });

  auto eo = std::make_shared<EvolutionBenchOptions>();
  CLI::App* ev = bench->add_subcommand(
      "evolution", "Evaluations per second of GA generations resumed from a checkpoint");
  ev->add_option("--checkpoint", eo->checkpoint,
                 "a checkpoint of a run (checkpoint_NNNNNN.yaml of a run directory)")
      ->capture_default_str()
      ->check(CLI::ExistingFile);
  ev->add_option("--experiment", eo->experiment,
                 "its run's experiment (default: experiment.yaml beside the checkpoint)")
      ->check(CLI::ExistingFile);
  ev->add_option("--generations", eo->generations, "generations timed")
      ->capture_default_str()
      ->check(CLI::Range(1, 100000));
  ev->add_option(flag_name(options::kThreads), eo->threads, "worker threads")
      ->capture_default_str()
      ->transform(option_check(options::kThreads));
  ev->add_option("--repeat", eo->repeat,
                 "times the generations are run from the checkpoint; "
                 "the median is reported")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000));
  ev->add_option("--set", eo->set,
                 "override a key after the checkpoint is matched to its experiment (what the "
                 "generations cost under other settings; repeatable)");
  add_allow_plugin_dirs_flag(*ev);
  ev->callback([eo] { run_evolution_bench(*eo); });
}

}  // namespace animat
