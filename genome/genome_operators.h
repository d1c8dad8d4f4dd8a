// Genetic operators (docs/model.md section 13): duplication, deletion, point mutations of type,
// sign and coordinates, and multipoint crossover. Every result passes find_invalid().
#pragma once

#include "base/rng.h"
#include "genome/genome.h"

namespace animat {

struct MutationParams {
  double p_duplication = 0.1;  // per offspring: copy a segment and insert it at a random place
  double p_deletion = 0.1;     // per offspring: remove a segment
  int segment_max = 4;         // segment length in elements, uniform in [1, segment_max]
  double p_type = 0.01;        // per element: P, T and D change to one of the other two
                               // (inputs and outputs keep their type and role)
  double p_sign = 0.01;        // per element: the sign flips
  double p_coord = 0.02;       // per element: coordinates move by a Gaussian step
  double coord_sigma = 0.5;    // standard deviation of that step (abstract units)
  double coord_min = 0.0;      // coordinates are reflected back into [coord_min, coord_max]
  double coord_max = 10.0;
  int min_elements = 1;      // deletion never goes below this
  int crossover_points = 2;  // cut points of multipoint crossover
  GenomeLimits limits;       // duplication and crossover never go above limits.max_elements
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
