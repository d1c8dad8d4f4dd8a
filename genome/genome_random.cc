#include "genome/genome_random.h"

#include <vector>

namespace animat {
namespace {

Element random_element(ElementType type, std::uint8_t role, const RandomGenomeParams& p, Rng& rng) {
  Element e;
  e.type = type;
  e.role = role;
  e.sign = rng.bernoulli(p.p_negative) ? -1 : 1;
  for (double& c : e.coords) c = rng.uniform(p.coord_min, p.coord_max);
  return e;
}

}  // namespace

Genome random_genome(const RandomGenomeParams& p, Rng& rng) {
  std::vector<std::vector<Element>> blocks;
  for (int u = 0; u < p.units; ++u) {
    std::vector<Element> unit;
    const auto np = rng.uniform_int(p.promoters_min, p.promoters_max);
    const auto ng = rng.uniform_int(p.genes_min, p.genes_max);
    for (int i = 0; i < np; ++i) unit.push_back(random_element(ElementType::kPromoter, 0, p, rng));
    for (int i = 0; i < ng; ++i) {
      const auto t = rng.bernoulli(p.p_diffusive) ? ElementType::kDiffusive : ElementType::kTf;
      unit.push_back(random_element(t, 0, p, rng));
    }
    blocks.push_back(std::move(unit));
  }
  // Special elements go between units so that they never split one.
  auto insert_special = [&](ElementType t, int role) {
    const auto at = rng.uniform_int(0, static_cast<std::int64_t>(blocks.size()));
    blocks.insert(blocks.begin() + at,
                  {random_element(t, static_cast<std::uint8_t>(role), p, rng)});
  };
  for (int r = 0; r < kNumInputs; ++r) insert_special(ElementType::kInput, r);
  for (int r = 0; r < kNumOutputs; ++r) insert_special(ElementType::kOutput, r);

  Genome g;
  for (const auto& b : blocks) g.elements.insert(g.elements.end(), b.begin(), b.end());
  return g;
}

Genome random_genome_at(const RandomGenomeParams& params, std::uint64_t seed, std::uint64_t index) {
  Rng rng(derive_seed(seed, {index}));
  return random_genome(params, rng);
}

}  // namespace animat
