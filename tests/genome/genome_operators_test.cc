#include "genome/genome_operators.h"

#include <gtest/gtest.h>

#include "tests/genome/test_helpers.h"

namespace animat {
namespace {

using namespace animat::test;

void expect_valid(const Genome& g, const MutationParams& p) {
  const auto bad = find_invalid(g, {p.max_elements});
  ASSERT_FALSE(bad.has_value()) << *bad;
  ASSERT_GE(static_cast<int>(g.elements.size()), p.min_elements);
  for (const Element& e : g.elements)
    for (double c : e.coords) ASSERT_TRUE(c >= p.coord_min && c <= p.coord_max) << c;
}

TEST(GenomeOperators, AlwaysYieldValidGenomes) {
  MutationParams p;
  p.p_duplication = 0.7;
  p.p_deletion = 0.7;
  p.p_type = 0.2;
  p.p_sign = 0.2;
  p.p_coord = 0.5;
  p.coord_sigma = 4.0;  // large steps exercise the reflection at both walls
  p.max_elements = 80;
  p.crossover_points = 3;
  for (int i = 0; i < 1000; ++i) {
    Rng rng(derive_seed(31, {static_cast<std::uint64_t>(i)}));
    Genome a = random_test_genome(32, i), b = random_test_genome(33, i);
    for (int round = 0; round < 20; ++round) {
      mutate(a, p, rng);
      expect_valid(a, p);
      Genome c = crossover(a, b, p, rng);
      expect_valid(c, p);
      b = std::move(c);
    }
  }
}

TEST(GenomeOperators, DeletionNeverEmptiesAGenome) {
  MutationParams p;
  Genome g{{P(1, 1), T(2, 2), T(3, 3)}};
  Rng rng(41);
  for (int i = 0; i < 100; ++i) delete_segment(g, p, rng);
  EXPECT_EQ(g.elements.size(), 1u);
}

TEST(GenomeOperators, DuplicationCopiesAnExistingSegmentAndRespectsTheLimit) {
  MutationParams p;
  p.max_elements = 60;
  Rng rng(42);
  Genome g = random_test_genome(43, 0);
  const std::size_t before = g.elements.size();
  duplicate_segment(g, p, rng);
  EXPECT_GT(g.elements.size(), before);
  EXPECT_LE(g.elements.size(), before + p.segment_max);
  for (int i = 0; i < 100; ++i) duplicate_segment(g, p, rng);
  EXPECT_LE(static_cast<int>(g.elements.size()), p.max_elements);
}

TEST(GenomeOperators, PointMutationKeepsSpecialElementsTypeAndRole) {
  MutationParams p;
  p.p_type = 1.0;
  const Genome orig = random_test_genome(44, 0);
  Genome g = orig;
  Rng rng(45);
  point_mutate(g, p, rng);
  ASSERT_EQ(g.elements.size(), orig.elements.size());
  for (std::size_t i = 0; i < g.elements.size(); ++i) {
    if (is_special(orig.elements[i].type)) {
      EXPECT_EQ(g.elements[i].type, orig.elements[i].type);
      EXPECT_EQ(g.elements[i].role, orig.elements[i].role);
    } else {
      EXPECT_NE(g.elements[i].type, orig.elements[i].type);  // p_type = 1 changes every one
      EXPECT_FALSE(is_special(g.elements[i].type));
    }
  }
}

TEST(GenomeOperators, CrossoverOfIdenticalParentsGivesTheParent) {
  MutationParams p;
  for (int points : {1, 2, 5}) {
    p.crossover_points = points;
    for (int i = 0; i < 200; ++i) {
      const Genome g = random_test_genome(46, i);
      Rng rng(derive_seed(47, {static_cast<std::uint64_t>(i)}));
      EXPECT_EQ(crossover(g, g, p, rng), g);
    }
  }
}

TEST(GenomeOperators, CrossoverMixesBothParents) {
  MutationParams p;
  const Genome a{std::vector<Element>(40, P(1, 1))};
  const Genome b{std::vector<Element>(40, T(2, 2))};
  int mixed = 0;
  for (int i = 0; i < 100; ++i) {
    Rng rng(derive_seed(48, {static_cast<std::uint64_t>(i)}));
    const Genome c = crossover(a, b, p, rng);
    bool has_a = false, has_b = false;
    for (const Element& e : c.elements) (e.type == ElementType::kPromoter ? has_a : has_b) = true;
    mixed += has_a && has_b;
  }
  EXPECT_GT(mixed, 80);
}

TEST(GenomeOperators, SameSeedSameOffspring) {
  MutationParams p;
  Genome a = random_test_genome(49, 0), b = a;
  Rng r1(50), r2(50);
  for (int i = 0; i < 50; ++i) {
    mutate(a, p, r1);
    mutate(b, p, r2);
  }
  EXPECT_EQ(a, b);
}

}  // namespace
}  // namespace animat
