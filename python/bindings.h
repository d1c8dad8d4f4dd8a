// The module's bindings, one file per concern: genomes (elements, operators), the inputs
// (experiments, genome files, plugins) and the runs (evaluation, assay, replay).
#pragma once

#include <pybind11/pybind11.h>

#include <cstdint>
#include <optional>
#include <string>

#include "genome/genome.h"
#include "genome/genome_file.h"

namespace animat::python {

// A genome as read from a file: its elements and its origin (an evolved champion's experiment
// hash, generation, fitness and evaluation seed).
struct GenomeRecord {
  Genome genome;
  GenomeOrigin origin;
  std::string source;

  std::optional<std::string> origin_value(std::string_view key) const;
  std::optional<double> recorded_fitness() const;        // origin.fitness
  std::optional<std::uint64_t> evaluation_seed() const;  // origin.evaluation_seed
};

void bind_genomes(pybind11::module_& m);
void bind_inputs(pybind11::module_& m);
void bind_runs(pybind11::module_& m);
void bind_evaluate_many(pybind11::module_& m);

}  // namespace animat::python
