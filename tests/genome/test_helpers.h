// Small builders shared by the genome tests.
#pragma once

#include "genome/genome.h"
#include "genome/genome_random.h"

namespace animat::test {

inline Element el(ElementType t, double x, double y, int sign = 1, int role = 0) {
  Element e;
  e.type = t;
  e.sign = static_cast<std::int8_t>(sign);
  e.role = static_cast<std::uint8_t>(role);
  e.coords = {x, y};
  return e;
}
inline Element P(double x, double y, int s = 1) {
  return el(ElementType::kPromoter, x, y, s);
}
inline Element T(double x, double y, int s = 1) {
  return el(ElementType::kTf, x, y, s);
}
inline Element D(double x, double y, int s = 1) {
  return el(ElementType::kDiffusive, x, y, s);
}
inline Element I(InputRole r, double x, double y, int s = 1) {
  return el(ElementType::kInput, x, y, s, static_cast<int>(r));
}
inline Element O(OutputRole r, double x, double y, int s = 1) {
  return el(ElementType::kOutput, x, y, s, static_cast<int>(r));
}

// Random genome number i of a test, from its own derived seed.
inline Genome random_test_genome(std::uint64_t test_seed, std::uint64_t i,
                                 const RandomGenomeParams& p = {}) {
  Rng rng(derive_seed(test_seed, {i}));
  return random_genome(p, rng);
}

}  // namespace animat::test
