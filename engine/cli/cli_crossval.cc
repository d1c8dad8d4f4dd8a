#include "engine/cli/cli_crossval.h"

#include <omp.h>

#include <fmt/format.h>

#include "base/atomic_file.h"
#include "base/provenance.h"
#include "engine/cli/cli_plugins.h"
#include "engine/studies/crossval.h"

namespace animat {
namespace {

struct CrossvalOptions {
  std::vector<std::string> files;
  std::string csv;
  int genomes = 0;
  std::vector<std::string> set;
};

void run(const CrossvalOptions& o) {
  check_output_file(o.csv);
  // Every file is read before anything runs, so a bad one stops the command at once.
  std::vector<Experiment> experiments;
  for (const std::string& f : o.files) {
    experiments.push_back(read_experiment_file(f));
    apply_overrides(experiments.back(), o.set);
  }
  for (const Experiment& e : experiments) check_plugin_names(e);
  if (o.genomes > 0) {
    std::string csv;
    for (const Experiment& e : experiments) {
      const GenomeCrossval g = run_genome_crossval(e, o.genomes, plugins_for(e));
      fmt::print("{}: {}", e.name, genome_crossval_report(g, e.model.tests.min_cells));
      csv += genome_crossval_csv(g);
    }
    if (!o.csv.empty()) write_file_atomic(o.csv, csv_with_provenance(csv, {omp_get_max_threads()}));
    return;
  }
  std::string csv = crossval_csv_header();
  for (const Experiment& e : experiments) {
    const std::vector<CrossvalRow> rows = run_crossval(e, plugins_for(e));
    fmt::print("{}\n", crossval_table(rows));
    for (const CrossvalRow& r : rows) csv += crossval_csv_row(r);
  }
  if (!o.csv.empty()) write_file_atomic(o.csv, csv_with_provenance(csv, {omp_get_max_threads()}));
}

}  // namespace

void add_crossval_command(CLI::App& app) {
  auto o = std::make_shared<CrossvalOptions>();
  CLI::App* cmd = app.add_subcommand(
      "crossval", "Compare physics backends on experiment scenes (experiments/crossval_*.yaml)");
  cmd->add_option("files", o->files, "experiment files")->required()->check(CLI::ExistingFile);
  cmd->add_option("--csv", o->csv,
                  "write one row per scene x horizon x backend pair (with --genomes: per genome)");
  cmd->add_option("--genomes", o->genomes,
                  "instead: test-1 displacement of N viable random genomes on each backend")
      ->check(CLI::Range(1, 100000));
  cmd->add_option("--set", o->set,
                  "override a key of every file, e.g. --set physics.box2d.substeps=64 "
                  "(repeatable)");
  add_allow_plugin_dirs_flag(*cmd);
  cmd->callback([o] { run(*o); });
}

}  // namespace animat
