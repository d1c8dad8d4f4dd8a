// `animat bench precision`: a work-precision study. Each method (backend, integrator, sub-steps;
// Box2D's iterations) runs the same scene; its cost per simulated step is set against its
// error relative to a reference (native RK4 at a very small step, whose own error is checked
// by halving that step), at a horizon before the scene's sensitivity to its start makes any
// two solvers diverge (measured: where a 1e-6 u nudge has grown past 1e-6 of the body length).
#pragma once

#include <string>
#include <vector>

#include "engine/config/experiment.h"
#include "engine/evaluation/components.h"

namespace animat {

struct PrecisionMethod {
  std::string backend;  // "native" or "box2d"
  Integrator integrator = Integrator::kSemiImplicitEuler;
  int substeps = 4;
  int velocity_iterations = Box2dParams{}.velocity_iterations;  // Box2D only
  int position_iterations = Box2dParams{}.position_iterations;
  std::string label() const;  // e.g. "native/rk4/16", "box2d/8x3/32"
  std::string curve() const;  // the method without its sub-steps: one curve of the plot
};

struct PrecisionPoint {
  PrecisionMethod method;
  double cost_us = 0.0;  // median over repeats, microseconds per simulated step
  double error = 0.0;    // RMS cell-position difference / body length at the horizon
  bool unstable = false;
};

struct PrecisionStudy {
  int horizon = 0;             // steps
  int divergence_horizon = 0;  // first checked horizon where the nudge had grown
  int reference_substeps = 0;
  double reference_error = 0.0;  // the reference against itself at half the sub-steps
  std::vector<PrecisionPoint> points;
};

struct PrecisionParams {
  int horizon = 100;
  int reference_substeps = 1024;
  int repeats = 3;
  std::vector<PrecisionMethod> methods;  // empty: the default set
};

std::vector<PrecisionMethod> default_precision_methods(bool quick);

// The long horizon, at the level evolution sees: test-1 displacement (development, then
// tests.locomotion_steps) of viable random genomes under each method, against the reference
// method; the error of the mean displacement and the rank correlation with the reference.
struct GenomePrecisionRow {
  PrecisionMethod method;
  double mean_displacement = 0.0;  // u
  double mean_abs_error = 0.0;     // mean |d - d_ref| / mean d_ref
  double spearman = 0.0;           // ranks against the reference
  double seconds = 0.0;            // wall time of all genomes
};

struct GenomePrecision {
  PrecisionMethod reference;
  int genomes = 0, drawn = 0;
  double reference_mean = 0.0;
  std::vector<GenomePrecisionRow> rows;
};

GenomePrecision run_genome_precision(const Experiment& e, int count,
                                     const std::vector<PrecisionMethod>& methods,
                                     const PrecisionMethod& reference, const Components& c);
std::string genome_precision_report(const GenomePrecision& g);

PrecisionStudy run_precision_study(const Experiment& scene, const PrecisionParams& p,
                                   const Components& c);
std::string precision_csv(const PrecisionStudy& s);
// Log-log plot of error against cost, one polyline per curve.
std::string precision_svg(const PrecisionStudy& s, const std::string& title);
// The cheapest method reaching each error level, and native/Box2D cost ratios at matched error.
std::string precision_summary(const PrecisionStudy& s);

}  // namespace animat
