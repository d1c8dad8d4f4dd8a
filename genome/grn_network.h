// A genome decoded once into dense matrices (docs/model.md section 2): the regulatory units, their
// products, and the weights of every carrier (input or product) on every site (unit or output).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "genome/genome.h"
#include "genome/genome_units.h"
#include "genome/grn_params.h"

namespace animat {

struct Product {
  int element = 0;  // index of its gene in Genome::elements
  int unit = 0;     // index into Network::units
  bool diffusive = false;
  bool pruned = false;  // cannot reach any output, so it is not simulated
};

struct Network {
  GrnParams params;
  std::vector<RegulatoryUnit> units;
  std::vector<Product> products;  // every gene of every unit, in genome order

  // Full, unpruned weights. Columns: the kNumInputs inputs, then every product.
  Eigen::MatrixXd unit_weights;    // units x carriers: sum over the unit's promoters
  Eigen::MatrixXd output_weights;  // kNumOutputs x carriers; input columns are always 0

  // The simulated network. Rows: kept products (each driven by its unit's activation), then
  // the kNumOutputs outputs. Columns: the kNumInputs inputs, then kept products.
  std::vector<int> kept;    // indices into products, in row order
  Eigen::MatrixXd weights;  // (kept + outputs) x (inputs + kept)
  Eigen::VectorXd c_max;    // max concentration of each row

  int num_kept() const { return static_cast<int>(kept.size()); }
};

// Decodes a genome. With prune, products that cannot reach any output are left out of
// the simulated network (they cannot change any output).
Network decode(const Genome& genome, const GrnParams& params, bool prune = true);

}  // namespace animat
