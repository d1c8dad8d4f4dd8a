#include "engine/cli/cli_bench.h"

#include <omp.h>

#include <filesystem>

#include <fmt/format.h>

#include "base/atomic_file.h"
#include "base/provenance.h"
#include "engine/cli/cli_plugins.h"
#include "engine/studies/precision_study.h"
#include "engine/studies/stability_study.h"

namespace animat {
namespace {

// A scene named relative to the working folder, else to the source tree this binary was built
// from (the defaults name the shipped scenes, which live there), so that the studies run from
// any folder.
Experiment read_scene(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path in_source = fs::path(ANIMAT_SOURCE_DIR) / path;
  if (!fs::exists(path, ec) && fs::path(path).is_relative() && fs::is_regular_file(in_source, ec))
    return read_experiment_file(in_source);
  return read_experiment_file(path);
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
}

}  // namespace animat
