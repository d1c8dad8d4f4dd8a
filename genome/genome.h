// A genome: a variable-length list of elements (docs/model.md section 1).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "genome/genome_element.h"

namespace animat {

struct Genome {
  std::vector<Element> elements;

  bool operator==(const Genome&) const = default;
};

// The most elements a genome may have: what every reader accepts, and what random genomes and
// mutation (ga.random_genome.units, ga.mutation.max_elements) are bounded by. 8000 elements of
// at most 105 bytes a line keep a genome file below kMaxGenomeBytes.
inline constexpr int kMaxGenomeElements = 8000;

// What every genome must satisfy, whatever made it (operators, files, random search).
struct GenomeLimits {
  int max_elements = kMaxGenomeElements;  // elements
};

// The first problem found, e.g. "element 7: sign must be +1 or -1", or nullopt when valid:
// known type, sign +1/-1, role in range for I/O and 0 otherwise, finite coordinates,
// at most max_elements elements.
std::optional<std::string> find_invalid(const Genome& genome, const GenomeLimits& limits = {});

}  // namespace animat
