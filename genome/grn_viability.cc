#include "genome/grn_viability.h"

#include <vector>

namespace animat {

std::array<bool, kNumOutputs> outputs_reached_from_inputs(const Network& net) {
  const int nu = static_cast<int>(net.units.size());
  const int np = static_cast<int>(net.products.size());
  std::vector<bool> unit_on(nu, false);
  for (int u = 0; u < nu; ++u)
    unit_on[u] = (net.unit_weights.row(u).head(kNumInputs).array() != 0).any();
  for (bool changed = true; changed;) {
    changed = false;
    for (int u = 0; u < nu; ++u) {
      if (unit_on[u]) continue;
      for (int p = 0; p < np && !unit_on[u]; ++p)
        if (unit_on[net.products[p].unit] && net.unit_weights(u, kNumInputs + p) != 0)
          unit_on[u] = true;
      changed = changed || unit_on[u];
    }
  }
  std::array<bool, kNumOutputs> reached{};
  for (int p = 0; p < np; ++p) {
    if (!unit_on[net.products[p].unit]) continue;
    for (int o = 0; o < kNumOutputs; ++o)
      reached[o] = reached[o] || net.output_weights(o, kNumInputs + p) != 0;
  }
  return reached;
}

bool has_input_output_paths(const Network& net) {
  const auto r = outputs_reached_from_inputs(net);
  return r[static_cast<int>(OutputRole::kDivision)] &&
         (r[static_cast<int>(OutputRole::kContraction)] ||
          r[static_cast<int>(OutputRole::kExpansion)]);
}

}  // namespace animat
