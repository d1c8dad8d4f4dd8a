// Regulatory units: one or more consecutive P followed by one or more consecutive genes
// (docs/model.md section 1). Genes with no P before them and trailing P code nothing. A special
// element (I, O) is not part of any unit and breaks a run, like any other non-matching type.
#pragma once

#include <vector>

#include "genome/genome.h"

namespace animat {

struct RegulatoryUnit {
  int first_promoter = 0;  // index into Genome::elements
  int num_promoters = 0;
  int first_gene = 0;  // == first_promoter + num_promoters
  int num_genes = 0;

  bool operator==(const RegulatoryUnit&) const = default;
};

std::vector<RegulatoryUnit> parse_units(const Genome& genome);

}  // namespace animat
