#include "genome/genome_units.h"

namespace animat {

std::vector<RegulatoryUnit> parse_units(const Genome& genome) {
  std::vector<RegulatoryUnit> units;
  const auto& el = genome.elements;
  const int n = static_cast<int>(el.size());
  int i = 0;
  while (i < n) {
    if (el[i].type != ElementType::kPromoter) {
      ++i;
      continue;
    }
    RegulatoryUnit u;
    u.first_promoter = i;
    while (i < n && el[i].type == ElementType::kPromoter) ++i;
    u.num_promoters = i - u.first_promoter;
    u.first_gene = i;
    while (i < n && is_gene(el[i].type)) ++i;
    u.num_genes = i - u.first_gene;
    if (u.num_genes > 0) units.push_back(u);
  }
  return units;
}

}  // namespace animat
