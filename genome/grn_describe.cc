#include "genome/grn_describe.h"

#include <fmt/format.h>

#include "genome/grn_viability.h"

namespace animat {
namespace {

std::string carrier_name(const Network& net, int col) {
  if (col < kNumInputs) return fmt::format("in:{}", input_role_name(col));
  const Product& p = net.products[col - kNumInputs];
  return fmt::format("p{}{}", col - kNumInputs, p.diffusive ? "(D)" : "(T)");
}

void append_weights(std::string& out, const Network& net, const Eigen::RowVectorXd& row) {
  bool any = false;
  for (int c = 0; c < row.size(); ++c) {
    if (row[c] == 0) continue;
    out += fmt::format(" {}={:+.4f}", carrier_name(net, c), row[c]);
    any = true;
  }
  if (!any) out += " (none)";
  out += '\n';
}

}  // namespace

std::string describe_network(const Genome& genome, const Network& net) {
  int pruned = 0;
  for (const Product& p : net.products) pruned += p.pruned;
  std::string out = fmt::format(
      "genome: {} elements, {} regulatory units, {} products ({} pruned, {} simulated)\n",
      genome.elements.size(), net.units.size(), net.products.size(), pruned, net.num_kept());
  for (std::size_t u = 0; u < net.units.size(); ++u) {
    const RegulatoryUnit& ru = net.units[u];
    out += fmt::format("unit {} (elements {}..{}): products", u, ru.first_promoter,
                       ru.first_gene + ru.num_genes - 1);
    for (std::size_t p = 0; p < net.products.size(); ++p)
      if (net.products[p].unit == static_cast<int>(u))
        out += fmt::format(" p{}{}{}", p, net.products[p].diffusive ? "(D)" : "(T)",
                           net.products[p].pruned ? "[pruned]" : "");
    out += "\n  regulated by:";
    append_weights(out, net, net.unit_weights.row(u));
  }
  for (int o = 0; o < kNumOutputs; ++o) {
    out += fmt::format("output {}: regulated by:", output_role_name(o));
    append_weights(out, net, net.output_weights.row(o));
  }
  const auto reached = outputs_reached_from_inputs(net);
  out += "outputs reached from an input:";
  for (int o = 0; o < kNumOutputs; ++o)
    if (reached[o]) out += fmt::format(" {}", output_role_name(o));
  out += fmt::format("\nviability check (i), input->output paths: {}\n",
                     has_input_output_paths(net) ? "pass" : "fail");
  return out;
}

}  // namespace animat
