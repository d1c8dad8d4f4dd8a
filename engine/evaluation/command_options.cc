#include "engine/evaluation/command_options.h"

#include <fmt/format.h>

namespace animat::options {

std::optional<std::string> assay_params_problem(const AssayParams& a,
                                                std::string (*name)(const NumberOption&)) {
  if (a.placements % 2 != 0)
    return fmt::format("{}: {} is odd (half left, half right)", name(kPlacements), a.placements);
  if (a.min_lengths > a.max_lengths)
    return fmt::format("{} {} exceeds {} {}", name(kMinLengths), a.min_lengths, name(kMaxLengths),
                       a.max_lengths);
  return std::nullopt;
}

}  // namespace animat::options
