// Genetic operators (docs/model.md section 13): duplication, deletion, point mutations of type,
// sign and coordinates, and multipoint crossover. Every result passes find_invalid().
#pragma once

#include "base/rng.h"
#include "genome/genome.h"

namespace animat {

// describe() is the one description of the keys (ga.mutation.*); the fields without a key are
// fixed by the model.
struct MutationParams {
  double p_duplication = 0.1;  // the copy is inserted at a random place
  double p_deletion = 0.1;
  int segment_max = 4;   // segment lengths are uniform in [1, segment_max]
  double p_type = 0.01;  // inputs and outputs keep their type and role
  double p_sign = 0.01;
  double p_coord = 0.02;
  double coord_sigma = 0.5;
  double coord_min = 0.0;  // coordinates are reflected back into [coord_min, coord_max]
  double coord_max = 10.0;
  int min_elements = 1;  // deletion never goes below this
  int crossover_points = 2;
  int max_elements = 1000;  // elements; duplication and crossover stop here

  template <typename Keys>
  void describe(Keys& k) {
    k("p_duplication", p_duplication, "", "per offspring: duplicate a segment", 0, 1);
    k("p_deletion", p_deletion, "", "per offspring: delete a segment", 0, 1);
    k("segment_max", segment_max, "elements", "longest duplicated or deleted segment", 1, 1000);
    k("p_type", p_type, "", "per element: P, T, D change type", 0, 1);
    k("p_sign", p_sign, "", "per element: the sign flips", 0, 1);
    k("p_coord", p_coord, "", "per element: coordinates take a Gaussian step", 0, 1);
    k("coord_sigma", coord_sigma, "coordinate units", "standard deviation of that step", 0, 1e6);
    k("crossover_points", crossover_points, "", "cut points of multipoint crossover", 1, 1000);
    k("max_elements", max_elements, "elements", "genomes never grow beyond this", 1,
      kMaxGenomeElements);
  }
};

void duplicate_segment(Genome& g, const MutationParams& p, Rng& rng);
void delete_segment(Genome& g, const MutationParams& p, Rng& rng);
void point_mutate(Genome& g, const MutationParams& p, Rng& rng);

// Applies duplication and deletion (each with its probability), then point mutations.
void mutate(Genome& g, const MutationParams& p, Rng& rng);

// Multipoint crossover of genomes of any lengths: the same relative cut points in both
// parents, segments taken alternately from a and b. Identical parents give the parent.
Genome crossover(const Genome& a, const Genome& b, const MutationParams& p, Rng& rng);

}  // namespace animat
