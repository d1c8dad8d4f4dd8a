// Cross-validation of physics backends (`animat crossval`): the same scene run on each backend,
// compared at several horizons; and, at the level evolution sees, test-1 displacement of many
// random viable genomes on each backend.
#pragma once

#include <string>
#include <vector>

#include "engine/config/experiment.h"
#include "engine/evaluation/experiment_scene.h"

namespace animat {

// One scene x horizon x backend pair. Lengths in u, costs in microseconds per step.
struct CrossvalRow {
  std::string scene;
  int horizon = 0;
  std::string backend_a, backend_b;  // a is the reference
  int cells_a = 0, cells_b = 0;
  double body_length = 0.0;         // u, largest distance between two cells of a (at least 2 r)
  double rms_over_length = 0.0;     // RMS cell-position difference / body length; NaN if the
                                    // bodies have different cells (development diverged)
  double com_a = 0.0, com_b = 0.0;  // u, centre-of-mass displacement since the start
  double com_rel_diff = 0.0;        // (com_b - com_a) / com_a
  double cost_a_us = 0.0, cost_b_us = 0.0;
  std::string note;  // why a backend stopped early (the guard's reason), else empty
};

// Rows for every backend against the first, then (crossval.perturbation > 0) the first against
// itself started from cells moved by that much: the scene's own sensitivity, a floor below
// which no two backends can agree.
std::vector<CrossvalRow> run_crossval(const Experiment& e, const Components& make);

std::string crossval_csv_header();
std::string crossval_csv_row(const CrossvalRow& r);
// The rows of one scene as aligned text tables, one per backend pair.
std::string crossval_table(const std::vector<CrossvalRow>& rows);

// Test-1 displacement of `count` random genomes that are viable on the reference backend
// (viability (i)-(iii) and tests.min_cells), each developed and tested on
// every backend of crossval.backends.
struct GenomeCrossval {
  std::vector<std::string> backends;
  std::vector<std::vector<double>> displacement;  // [backend][genome], u; 0 when unstable
  std::vector<int> index;  // per genome: its place in the seed's sequence (animat genome --index)
  std::vector<int> cells;  // per genome, on the reference backend
  std::vector<int> unstable;    // per backend: genomes the guard stopped
  std::vector<double> seconds;  // per backend: wall time of all genomes
  int tried = 0;                // random genomes drawn to find `count`
};

GenomeCrossval run_genome_crossval(const Experiment& e, int count, const Components& make);
std::string genome_crossval_report(const GenomeCrossval& g, int min_cells);
// One row per genome: index, cells, then the displacement on each backend.
std::string genome_crossval_csv(const GenomeCrossval& g);

}  // namespace animat
