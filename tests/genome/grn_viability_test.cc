#include "genome/grn_viability.h"

#include <gtest/gtest.h>

#include "tests/genome/test_helpers.h"

namespace animat {
namespace {

using namespace animat::test;

// bias -> unit 0 (P at 0,0; T at 5,5) -> outputs at 5,5.
Genome chain(OutputRole a, OutputRole b) {
  return Genome{{I(InputRole::kBias, 0, 0), P(0, 0), T(5, 5), O(a, 5, 5), O(b, 5.5, 5)}};
}

TEST(GrnViability, PathFromInputToDivisionAndExpansionPasses) {
  EXPECT_TRUE(
      has_input_output_paths(decode(chain(OutputRole::kDivision, OutputRole::kExpansion), {})));
  EXPECT_TRUE(
      has_input_output_paths(decode(chain(OutputRole::kDivision, OutputRole::kContraction), {})));
}

TEST(GrnViability, MissingDivisionOrActuationFails) {
  EXPECT_FALSE(
      has_input_output_paths(decode(chain(OutputRole::kExpansion, OutputRole::kContraction), {})));
  EXPECT_FALSE(
      has_input_output_paths(decode(chain(OutputRole::kDivision, OutputRole::kRotateLeft), {})));
}

TEST(GrnViability, OutputsReachedOnlyThroughUnitsDrivenByAnInput) {
  // The unit's promoter is far from the input: the product reaches the outputs, no input does.
  const Genome g{{I(InputRole::kBias, 9, 0), P(0, 0), T(5, 5), O(OutputRole::kDivision, 5, 5),
                  O(OutputRole::kExpansion, 5, 5)}};
  const Network net = decode(g, {});
  EXPECT_FALSE(has_input_output_paths(net));
  // A second unit, driven by the input, whose product activates the first unit.
  Genome g2 = g;
  g2.elements.push_back(P(9, 0.5));
  g2.elements.push_back(T(0, 0.5));
  EXPECT_TRUE(has_input_output_paths(decode(g2, {})));
}

TEST(GrnViability, DirectInputOutputProximityDoesNotCount) {
  const Genome g{
      {I(InputRole::kBias, 5, 5), O(OutputRole::kDivision, 5, 5), O(OutputRole::kExpansion, 5, 5)}};
  EXPECT_FALSE(has_input_output_paths(decode(g, {})));
}

}  // namespace
}  // namespace animat
