// The numeric options that the CLI's flags and the Python module's arguments share, with their
// ranges: both check a value with option_problem() (base/number_check.h) against these, and the
// assay's options against each other with assay_params_problem().
#pragma once

#include <optional>
#include <string>

#include "base/number_check.h"
#include "engine/evaluation/assay.h"

namespace animat::options {

using enum NumberKind;

inline constexpr NumberOption kPlacements{"placements", kWhole, 2, 100000};
inline constexpr NumberOption kAssaySeed{"seed", kUnsigned, 0, 0};
inline constexpr NumberOption kEvalSeed{"eval_seed", kUnsigned, 0, 0};
inline constexpr NumberOption kMinReach{"min_reach", kReal, 0, 1};
inline constexpr NumberOption kMinAdvantage{"min_advantage", kReal, 0, 1};
inline constexpr NumberOption kMinTravel{"min_travel", kReal, 0, 1000};
inline constexpr NumberOption kMinLengths{"min_lengths", kReal, 0, 1000};
inline constexpr NumberOption kMaxLengths{"max_lengths", kReal, 0, 1000};
// Each foraging food test may last tests.food_steps: 1000 keeps a foraging run within minutes.
inline constexpr NumberOption kForageTests{"forage_tests", kWhole, 1, 1000};
// Draws per size of a robustness sweep (each a whole assay).
inline constexpr NumberOption kDraws{"draws", kWhole, 1, 1000};
inline constexpr NumberOption kThreads{"threads", kWhole, 1, 4096};
inline constexpr NumberOption kStride{"stride", kWhole, 1, 100000};
inline constexpr NumberOption kGenomeSeed{"seed", kUnsigned, 0, 0};
inline constexpr NumberOption kGenomeIndex{"index", kUnsigned, 0, 0};

// What is wrong across the assay's options, each already within its range: an odd number of
// placements (half go left, half right), min_lengths above max_lengths. `name` is how the
// caller calls an option (flag_name for the CLI).
std::optional<std::string> assay_params_problem(const AssayParams& a,
                                                std::string (*name)(const NumberOption&));

}  // namespace animat::options
