#include "genome/grn_network.h"

#include "genome/grn_affinity.h"

namespace animat {
namespace {

// Which products can reach an output through a chain of non-zero weights.
std::vector<bool> reaches_output(const Network& net) {
  const int np = static_cast<int>(net.products.size());
  std::vector<bool> reach(np, false);
  for (int p = 0; p < np; ++p)
    reach[p] = (net.output_weights.col(kNumInputs + p).array() != 0).any();
  for (bool changed = true; changed;) {
    changed = false;
    for (int p = 0; p < np; ++p) {
      if (reach[p]) continue;
      for (int q = 0; q < np && !reach[p]; ++q)
        if (reach[q] && net.unit_weights(net.products[q].unit, kNumInputs + p) != 0)
          reach[p] = true;
      changed = changed || reach[p];
    }
  }
  return reach;
}

}  // namespace

Network decode(const Genome& genome, const GrnParams& params, bool prune) {
  Network net;
  net.params = params;
  net.units = parse_units(genome);
  const auto& el = genome.elements;
  for (int u = 0; u < static_cast<int>(net.units.size()); ++u) {
    const RegulatoryUnit& ru = net.units[u];
    for (int g = ru.first_gene; g < ru.first_gene + ru.num_genes; ++g)
      net.products.push_back({g, u, el[g].type == ElementType::kDiffusive, false});
  }
  const int nu = static_cast<int>(net.units.size());
  const int np = static_cast<int>(net.products.size());
  const int nc = kNumInputs + np;

  // Carrier elements of each column: every I element of that role, or the product's gene.
  std::vector<std::vector<int>> carriers(nc);
  for (int i = 0; i < static_cast<int>(el.size()); ++i)
    if (el[i].type == ElementType::kInput) carriers[el[i].role].push_back(i);
  for (int p = 0; p < np; ++p) carriers[kNumInputs + p].push_back(net.products[p].element);

  net.unit_weights = Eigen::MatrixXd::Zero(nu, nc);
  for (int u = 0; u < nu; ++u)
    for (int b = net.units[u].first_promoter; b < net.units[u].first_gene; ++b)
      for (int c = 0; c < nc; ++c)
        for (int a : carriers[c]) net.unit_weights(u, c) += affinity(el[a], el[b], params);

  // Outputs are regulated by products only: an input never connects to an output [paper].
  net.output_weights = Eigen::MatrixXd::Zero(kNumOutputs, nc);
  for (const Element& site : el) {
    if (site.type != ElementType::kOutput) continue;
    for (int c = kNumInputs; c < nc; ++c)
      for (int a : carriers[c]) net.output_weights(site.role, c) += affinity(el[a], site, params);
  }

  if (prune) {
    const std::vector<bool> reach = reaches_output(net);
    for (int p = 0; p < np; ++p) net.products[p].pruned = !reach[p];
  }
  for (int p = 0; p < np; ++p)
    if (!net.products[p].pruned) net.kept.push_back(p);

  const int nk = net.num_kept();
  net.weights = Eigen::MatrixXd::Zero(nk + kNumOutputs, kNumInputs + nk);
  net.c_max.resize(nk + kNumOutputs);
  auto source_col = [&](int col) {
    return col < kNumInputs ? col : kNumInputs + net.kept[col - kNumInputs];
  };
  for (int col = 0; col < kNumInputs + nk; ++col) {
    for (int r = 0; r < nk; ++r)
      net.weights(r, col) = net.unit_weights(net.products[net.kept[r]].unit, source_col(col));
    for (int o = 0; o < kNumOutputs; ++o)
      net.weights(nk + o, col) = net.output_weights(o, source_col(col));
  }
  for (int r = 0; r < nk; ++r)
    net.c_max[r] = net.products[net.kept[r]].diffusive ? params.diffusive_max : params.tf_max;
  net.c_max.tail(kNumOutputs).setConstant(params.output_max);
  return net;
}

}  // namespace animat
