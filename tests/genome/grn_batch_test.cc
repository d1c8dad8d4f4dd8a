#include "genome/grn_batch.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "genome/grn_step.h"

#include <cstring>

#include "base/rng.h"
#include "tests/genome/test_helpers.h"

namespace animat {
namespace {

using namespace animat::test;
constexpr int kBias = static_cast<int>(InputRole::kBias);

// I(bias) at (0,0), P at (1,0), T at (1,0): w(bias->unit) = 1 - 1/2 = 0.5, w(T->unit) = 1.
// By hand, c_{n+1} = c_n + 0.1 * (tanh(0.5 + c_n) - c_n) from c_0 = 0.
TEST(GrnBatch, HandBuiltThreeElementNetworkMatchesHandValues) {
  const Genome g{{I(InputRole::kBias, 0, 0), P(1, 0), T(1, 0)}};
  const Network net = decode(g, GrnParams{}, /*prune=*/false);
  ASSERT_EQ(net.num_kept(), 1);
  EXPECT_DOUBLE_EQ(net.weights(0, kBias), 0.5);
  EXPECT_DOUBLE_EQ(net.weights(0, kNumInputs + 0), 1.0);

  GrnBatch<double> grn(net, 1);
  grn.set_num_cells(1);
  grn.input(kBias, 0) = 1.0;
  const double expected[] = {0.046211715726000975, 0.09135810311360691, 0.13530945947425735,
                             0.17794824917089425};
  for (double e : expected) {
    grn.step();
    EXPECT_NEAR(grn.products()(0, 0), e, 1e-15);
  }
}

TEST(GrnBatch, FloatTracksDouble) {
  const Genome g{{I(InputRole::kBias, 0, 0), P(1, 0), T(1, 0)}};
  const Network net = decode(g, GrnParams{}, false);
  GrnBatch<double> d(net, 1);
  GrnBatch<float> f(net, 1);
  d.set_num_cells(1);
  f.set_num_cells(1);
  d.input(kBias, 0) = 1;
  f.input(kBias, 0) = 1;
  for (int s = 0; s < 200; ++s) {
    d.step();
    f.step();
    ASSERT_NEAR(f.products()(0, 0), d.products()(0, 0), 1e-5);
  }
}

// With no decay, a saturated activation would push past the bounds: the step clamps.
TEST(GrnBatch, ClampsTfAndOutputsToOneAndDiffusiveToTen) {
  GrnParams p;
  p.decay = 0.0;
  p.dt = 1.0;
  // Unit 0 (strongly activated by the bias): a TF and a diffusive product.
  // Unit 1 (strongly repressed by the bias): a TF. The output reads unit 0's TF.
  const Genome g{{I(InputRole::kBias, 0, 0), P(0, 0), P(0, 0), T(5, 5), D(5, 5), P(0, 0, -1),
                  P(0, 0, -1), T(8, 8), O(OutputRole::kExpansion, 5, 5)}};
  const Network net = decode(g, p, false);
  ASSERT_EQ(net.num_kept(), 3);
  GrnBatch<double> grn(net, 2);
  grn.set_num_cells(2);
  grn.input(kBias, 0) = grn.input(kBias, 1) = 1.0;
  grn.products()(2, 1) = 0.3;
  for (int s = 0; s < 50; ++s) {
    grn.step();
    for (int j = 0; j < 2; ++j) {
      EXPECT_LE(grn.products()(0, j), 1.0);
      EXPECT_LE(grn.products()(1, j), 10.0);
      EXPECT_GE(grn.products()(2, j), 0.0);
      EXPECT_LE(grn.output(static_cast<int>(OutputRole::kExpansion), j), 1.0);
    }
  }
  EXPECT_EQ(grn.products()(0, 0), 1.0);
  EXPECT_EQ(grn.products()(1, 0), 10.0);
  EXPECT_EQ(grn.products()(2, 1), 0.0);
  EXPECT_EQ(grn.output(static_cast<int>(OutputRole::kExpansion), 0), 1.0);
}

TEST(GrnBatch, ConcentrationAboveMaximumIsClampedAtTheNextStep) {
  const Genome g{{I(InputRole::kBias, 0, 0), P(0, 0), D(5, 5), O(OutputRole::kDivision, 5, 5)}};
  const Network net = decode(g, GrnParams{}, false);
  GrnBatch<double> grn(net, 1);
  grn.set_num_cells(1);
  grn.products()(0, 0) = 50.0;  // e.g. piled up by diffusion
  grn.step();
  EXPECT_EQ(grn.products()(0, 0), 10.0);
}

TEST(GrnBatch, StaysWithinBoundsOnRandomGenomes) {
  for (int i = 0; i < 200; ++i) {
    const Network net = decode(random_test_genome(11, i), GrnParams{});
    GrnBatch<float> grn(net, 4);
    grn.set_num_cells(4);
    for (int j = 0; j < 4; ++j) {
      grn.input(kBias, j) = 1;
      grn.input(0, j) = 0.25f * j;
    }
    for (int s = 0; s < 300; ++s) grn.step();
    EXPECT_TRUE((grn.products().array() >= 0).all());
    EXPECT_TRUE((grn.outputs().array() >= 0).all() && (grn.outputs().array() <= 1).all());
    for (int r = 0; r < grn.num_kept(); ++r) {
      const double cap = net.products[net.kept[r]].diffusive ? 10.0 : 1.0;
      EXPECT_TRUE((grn.products().row(r).array() <= cap).all());
    }
  }
}

TEST(GrnBatch, NoInputToOutputEdgeEvenWhenPointsCoincide) {
  const Genome g{{I(InputRole::kBias, 3, 3), O(OutputRole::kDivision, 3, 3), P(9, 9), T(9, 9)}};
  const Network net = decode(g, GrnParams{}, false);
  EXPECT_TRUE((net.output_weights.leftCols(kNumInputs).array() == 0).all());
  GrnBatch<double> grn(net, 1);
  grn.set_num_cells(1);
  grn.input(kBias, 0) = 1;
  for (int s = 0; s < 100; ++s) grn.step();
  EXPECT_EQ(grn.output(static_cast<int>(OutputRole::kDivision), 0), 0.0);

  for (int i = 0; i < 1000; ++i) {
    const Network r = decode(random_test_genome(12, i), GrnParams{});
    ASSERT_TRUE((r.output_weights.leftCols(kNumInputs).array() == 0).all());
    ASSERT_TRUE((r.weights.bottomRows(kNumOutputs).leftCols(kNumInputs).array() == 0).all());
  }
}

TEST(GrnBatch, CopyCellCopiesEveryConcentration) {
  const Network net = decode(random_test_genome(13, 0), GrnParams{});
  GrnBatch<double> grn(net, 2);
  grn.set_num_cells(1);
  grn.input(kBias, 0) = 1;
  for (int s = 0; s < 50; ++s) grn.step();
  grn.set_num_cells(2);
  grn.copy_cell(0, 1);
  EXPECT_EQ(grn.products().col(0), grn.products().col(1));
  EXPECT_EQ(grn.outputs().col(0), grn.outputs().col(1));
  EXPECT_EQ(grn.inputs().col(0), grn.inputs().col(1));
}

template <typename T>
bool bit_identical(const Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>& a,
                   const Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() &&
         std::memcmp(a.data(), b.data(), sizeof(T) * a.size()) == 0;
}

template <typename T>
void expect_pruning_keeps_outputs_bit_identical(std::uint64_t seed) {
  using M = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>;
  constexpr int kCells = 6;  // one group of four cells and two single cells
  int pruned_any = 0;
  for (int i = 0; i < 1000; ++i) {
    const Genome g = random_test_genome(seed, i);
    const Network full = decode(g, GrnParams{}, false);
    const Network pruned = decode(g, GrnParams{}, true);
    pruned_any += pruned.num_kept() < full.num_kept();
    GrnBatch<T> a(full, kCells), b(pruned, kCells);
    a.set_num_cells(kCells);
    b.set_num_cells(kCells);
    Rng rng(derive_seed(seed, {static_cast<std::uint64_t>(i), 1}));
    for (int j = 0; j < kCells; ++j)
      for (int k = 0; k < kNumInputs; ++k)
        a.input(k, j) = b.input(k, j) = static_cast<T>(rng.uniform());
    for (int s = 0; s < 1000; ++s) {
      a.step();
      b.step();
      ASSERT_TRUE(bit_identical<T>(M(a.outputs()), M(b.outputs())))
          << "genome " << i << " step " << s;
    }
  }
  EXPECT_GT(pruned_any, 500);  // the test exercises pruning on most genomes
}

TEST(GrnBatch, PruningLeavesOutputsBitIdenticalDouble) {
  expect_pruning_keeps_outputs_bit_identical<double>(21);
}
TEST(GrnBatch, PruningLeavesOutputsBitIdenticalFloat) {
  expect_pruning_keeps_outputs_bit_identical<float>(22);
}

// Leaving inputs that are 0 out of the sums (skips.silent_inputs) changes no bit, whatever the
// mask, the genome or the precision; and a silent input that is not 0 does change the result,
// so the mask really removes work.
template <typename T>
void expect_silent_inputs_bit_identical(std::uint64_t seed) {
  using M = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>;
  constexpr int kCells = 5;
  int differed = 0;
  for (int i = 0; i < 100; ++i) {
    const Network net = decode(random_test_genome(seed, i), GrnParams{});
    const unsigned mask = 1u + static_cast<unsigned>(i) % ((1u << kNumInputs) - 1);  // not 0
    GrnBatch<T> all(net, kCells), skipping(net, kCells), wrong(net, kCells);
    for (GrnBatch<T>* b : {&all, &skipping, &wrong}) b->set_num_cells(kCells);
    skipping.set_silent_inputs(mask);
    wrong.set_silent_inputs(mask);
    Rng rng(derive_seed(seed, {static_cast<std::uint64_t>(i), 2}));
    for (int j = 0; j < kCells; ++j)
      for (int k = 0; k < kNumInputs; ++k) {
        const T v = static_cast<T>(rng.uniform());
        const T c = mask >> k & 1u ? T(0) : v;
        all.input(k, j) = skipping.input(k, j) = c;
        wrong.input(k, j) = v;
      }
    for (int s = 0; s < 300; ++s) {
      all.step();
      skipping.step();
      wrong.step();
      ASSERT_TRUE(bit_identical<T>(M(all.products()), M(skipping.products())))
          << "genome " << i << " mask " << mask << " step " << s;
      ASSERT_TRUE(bit_identical<T>(M(all.outputs()), M(skipping.outputs())))
          << "genome " << i << " mask " << mask << " step " << s;
    }
    differed += !bit_identical<T>(M(all.products()), M(wrong.products()));
  }
  EXPECT_GT(differed, 10);  // sparse random networks leave many inputs unconnected
}

TEST(GrnBatch, SilentInputsLeaveTheResultBitIdenticalFloat) {
  expect_silent_inputs_bit_identical<float>(24);
}
TEST(GrnBatch, SilentInputsLeaveTheResultBitIdenticalDouble) {
  expect_silent_inputs_bit_identical<double>(25);
}

// A cell's concentrations do not depend on how many cells share the batch or where it sits.
TEST(GrnBatch, CellResultIndependentOfBatchSizeAndPosition) {
  const Network net = decode(random_test_genome(23, 5), GrnParams{});
  GrnBatch<float> one(net, 1), many(net, 9);
  one.set_num_cells(1);
  many.set_num_cells(9);
  for (int j = 0; j < 9; ++j) {
    many.input(kBias, j) = 1;
    many.input(0, j) = 0.1f * j;
  }
  one.input(kBias, 0) = 1;
  one.input(0, 0) = 0.1f * 6;  // the same inputs as cell 6, which the batch computes singly
  for (int s = 0; s < 500; ++s) {
    one.step();
    many.step();
  }
  EXPECT_TRUE(bit_identical<float>(Eigen::MatrixXf(one.products()),
                                   Eigen::MatrixXf(many.products().col(6))));
  EXPECT_TRUE(
      bit_identical<float>(Eigen::MatrixXf(one.outputs()), Eigen::MatrixXf(many.outputs().col(6))));
}

TEST(GrnNetwork, PrunedProductsReachNoOutput) {
  const Genome g{{I(InputRole::kBias, 0, 0), P(0, 0), T(5, 5), P(9, 9), T(0, 0),
                  O(OutputRole::kDivision, 5, 5)}};
  // Unit 0 (product at 5,5) drives the output; unit 1's product (at 0,0) regulates only unit 0's
  // promoter... which means it reaches the output through unit 0.
  const Network n1 = decode(g, GrnParams{});
  EXPECT_EQ(n1.num_kept(), 2);
  // Move the second product away from every site: it now reaches nothing and is pruned.
  Genome g2 = g;
  g2.elements[4].coords = {2.5, 9};
  const Network n2 = decode(g2, GrnParams{});
  ASSERT_EQ(n2.products.size(), 2u);
  EXPECT_FALSE(n2.products[0].pruned);
  EXPECT_TRUE(n2.products[1].pruned);
  EXPECT_EQ(n2.num_kept(), 1);
}

// The float GRN's tanh: within 1.5e-7 relative of the library's double tanh (about one ulp)
// from -12 to 12, odd, 1 beyond 10, and exactly the argument for the tiniest.
TEST(GrnTanh, IsTanhToAboutOneUlp) {
  double worst = 0.0;
  for (double x = -12.0; x <= 12.0; x += 1.3e-4) {
    const float xf = static_cast<float>(x);
    const double ref = std::tanh(static_cast<double>(xf));
    const double got = grn_tanh(xf);
    worst = std::max(worst, std::abs(got - ref) / std::max(std::abs(ref), 1e-30));
    EXPECT_EQ(grn_tanh(-xf), -grn_tanh(xf)) << x;
  }
  EXPECT_LE(worst, 1.5e-7);
  EXPECT_EQ(grn_tanh(10.5f), 1.0f);
  EXPECT_EQ(grn_tanh(-1e4f), -1.0f);
  EXPECT_EQ(grn_tanh(1e-30f), 1e-30f);
  EXPECT_EQ(grn_tanh(0.0f), 0.0f);
}

}  // namespace
}  // namespace animat
