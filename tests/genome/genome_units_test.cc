#include "genome/genome_units.h"

#include <gtest/gtest.h>

#include "tests/genome/test_helpers.h"

namespace animat {
namespace {

using namespace animat::test;

TEST(GenomeUnits, EmptyGenomeHasNoUnits) {
  EXPECT_TRUE(parse_units(Genome{}).empty());
}

TEST(GenomeUnits, LeadingGenesCodeNothing) {
  const Genome g{{T(0, 0), D(1, 1), P(2, 2), T(3, 3)}};
  const auto units = parse_units(g);
  ASSERT_EQ(units.size(), 1u);
  EXPECT_EQ(units[0], (RegulatoryUnit{2, 1, 3, 1}));
}

TEST(GenomeUnits, TrailingPromotersCodeNothing) {
  const Genome g{{P(0, 0), T(1, 1), P(2, 2), P(3, 3)}};
  const auto units = parse_units(g);
  ASSERT_EQ(units.size(), 1u);
  EXPECT_EQ(units[0], (RegulatoryUnit{0, 1, 1, 1}));
}

TEST(GenomeUnits, OnlySpecialElementsGiveNoUnits) {
  const Genome g{
      {I(InputRole::kBias, 0, 0), O(OutputRole::kDivision, 1, 1), I(InputRole::kFood, 2, 2)}};
  EXPECT_TRUE(parse_units(g).empty());
}

TEST(GenomeUnits, ConsecutivePromotersAndGenesFormOneUnit) {
  const Genome g{{P(0, 0), P(1, 1), T(2, 2), D(3, 3), T(4, 4), P(5, 5), D(6, 6)}};
  const auto units = parse_units(g);
  ASSERT_EQ(units.size(), 2u);
  EXPECT_EQ(units[0], (RegulatoryUnit{0, 2, 2, 3}));
  EXPECT_EQ(units[1], (RegulatoryUnit{5, 1, 6, 1}));
}

TEST(GenomeUnits, SpecialElementBreaksARun) {
  // P I T: the promoter is trailing (no gene right after it) and the gene has no promoter.
  const Genome a{{P(0, 0), I(InputRole::kBias, 1, 1), T(2, 2)}};
  EXPECT_TRUE(parse_units(a).empty());
  // P T O T: the second gene is cut off from the unit.
  const Genome b{{P(0, 0), T(1, 1), O(OutputRole::kExpansion, 2, 2), T(3, 3)}};
  const auto units = parse_units(b);
  ASSERT_EQ(units.size(), 1u);
  EXPECT_EQ(units[0].num_genes, 1);
}

TEST(GenomeUnits, GenesWithoutPromoterBetweenUnitsAreSkipped) {
  const Genome g{{P(0, 0), T(1, 1), P(2, 2), P(3, 3), T(4, 4), T(5, 5)}};
  const auto units = parse_units(g);
  ASSERT_EQ(units.size(), 2u);
  EXPECT_EQ(units[1], (RegulatoryUnit{2, 2, 4, 2}));
}

}  // namespace
}  // namespace animat
