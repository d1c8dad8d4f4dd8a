// Human-readable printout of a decoded network: units, products, weights, what was pruned.
#pragma once

#include <string>

#include "genome/genome.h"
#include "genome/grn_network.h"

namespace animat {

std::string describe_network(const Genome& genome, const Network& net);

}  // namespace animat
