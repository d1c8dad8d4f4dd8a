#include "genome/genome.h"

#include <fmt/format.h>
#include <cmath>

namespace animat {

std::optional<std::string> find_invalid(const Genome& genome, const GenomeLimits& limits) {
  const auto n = static_cast<int>(genome.elements.size());
  if (n > limits.max_elements)
    return fmt::format("{} elements, more than the limit of {}", n, limits.max_elements);
  for (int i = 0; i < n; ++i) {
    const Element& e = genome.elements[i];
    const auto t = static_cast<int>(e.type);
    if (t < 0 || t > static_cast<int>(ElementType::kOutput))
      return fmt::format("element {}: unknown type {}", i, t);
    if (e.sign != 1 && e.sign != -1) return fmt::format("element {}: sign must be +1 or -1", i);
    const int roles = e.type == ElementType::kInput    ? kNumInputs
                      : e.type == ElementType::kOutput ? kNumOutputs
                                                       : 1;
    if (e.role >= roles) return fmt::format("element {}: role {} out of range", i, int{e.role});
    for (double c : e.coords)
      if (!std::isfinite(c)) return fmt::format("element {}: coordinate is not finite", i);
  }
  return std::nullopt;
}

}  // namespace animat
