// The affinity kernel between a product-carrying element (gene or input) and a regulatory
// site (promoter or output): zero beyond a distance, maximal where the points coincide.
#pragma once

#include <cmath>

#include "genome/genome_element.h"
#include "genome/grn_params.h"

namespace animat {

inline double affinity(const Element& carrier, const Element& site, const GrnParams& p) {
  const double dx = carrier.coords[0] - site.coords[0];
  const double dy = carrier.coords[1] - site.coords[1];
  const double d = std::sqrt(dx * dx + dy * dy);
  if (d >= p.affinity_distance) return 0.0;
  return carrier.sign * site.sign * p.affinity_max * (1.0 - d / p.affinity_distance);
}

}  // namespace animat
