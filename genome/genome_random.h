// Random genomes (docs/model.md sections 1 and 13): regulatory units of a few promoters and genes,
// one input and one output of every role placed between units.
#pragma once

#include "base/rng.h"
#include "genome/genome.h"

namespace animat {

// describe() is the one description of the keys (ga.random_genome.*); the fields without a key
// are fixed by the model.
struct RandomGenomeParams {
  int units = 10;
  int promoters_min = 1;  // P elements per unit, drawn uniformly in [min, max]
  int promoters_max = 3;
  int genes_min = 1;  // genes per unit, drawn uniformly in [min, max]
  int genes_max = 3;
  double p_diffusive = 0.2;  // [paper: "less often"]
  double p_negative = 0.5;   // probability of sign -1
  double coord_min = 0.0;    // coordinates uniform in [coord_min, coord_max]^2 (abstract units)
  double coord_max = 10.0;

  // The most units: a random genome of them stays within kMaxGenomeElements.
  static constexpr int kMaxUnits = 1000;

  template <typename Keys>
  void describe(Keys& k) {
    k("units", units, "", "regulatory units of a random genome", 1, kMaxUnits);
    k("p_diffusive", p_diffusive, "", "probability that a gene is D rather than T", 0, 1);
  }
};

static_assert(RandomGenomeParams::kMaxUnits *
                      (RandomGenomeParams{}.promoters_max + RandomGenomeParams{}.genes_max) +
                  kNumInputs + kNumOutputs <=
              kMaxGenomeElements);

Genome random_genome(const RandomGenomeParams& params, Rng& rng);

// Genome `index` of the sequence drawn from `seed` (each from its own derived generator): what
// `animat genome --random --seed S --index K` writes and the studies over random genomes use.
Genome random_genome_at(const RandomGenomeParams& params, std::uint64_t seed, std::uint64_t index);

}  // namespace animat
