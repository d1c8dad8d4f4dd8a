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

// What every genome must satisfy, whatever made it (operators, files, random search).
struct GenomeLimits {
  int max_elements = 1000;  // elements; caps genome growth by duplication
};

// The first problem found, e.g. "element 7: sign must be +1 or -1", or nullopt when valid:
// known type, sign +1/-1, role in range for I/O and 0 otherwise, finite coordinates,
// at most max_elements elements.
std::optional<std::string> find_invalid(const Genome& genome, const GenomeLimits& limits = {});

}  // namespace animat
