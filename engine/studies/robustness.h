// A robustness sweep: the chemotaxis assay of one genome under a perturbation at each of a list
// of sizes (one experiment key, e.g. perturbation.broken_springs), several draws per size, each
// draw a different perturbation.seed (which springs break, which cells die, the noise). Reach
// with the signal, reach blind and the turn toward the food, with their spread over the draws,
// against the size: at which size does a turner stop being chemotactic?
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "engine/config/experiment.h"
#include "engine/evaluation/assay.h"
#include "engine/evaluation/components.h"
#include "genome/genome.h"

namespace animat {

struct RobustnessParams {
  std::string key;                  // the experiment key swept
  std::vector<std::string> values;  // its sizes, as --set takes them
  int draws = 5;                    // draws per size: perturbation.seed = first_seed + draw
  std::string option = "--sweep";   // what errors call the sweep (the flag, or an argument)
};

// "KEY=V1,V2,..." (as --sweep takes it) with `draws` draws per size. Throws InputError
// "OPTION SWEEP: problem" when it is not of that form.
RobustnessParams parse_sweep(std::string_view sweep, int draws, std::string_view option);

// Over the draws of one size: the mean, the smallest and the largest.
struct Spread {  // over the finite values
  double mean = 0.0, lo = 0.0, hi = 0.0;
};

struct RobustnessLevel {
  std::string value;
  double size = 0.0;  // the value as a number (the plot's x)
  // Per draw, both sides together: reach rates with the signal and blind, the turn toward the
  // food with the signal (degrees; NaN where the damaged body is not viable, whose reach is
  // 0), and how many draws the assay finds chemotactic, swimming, not viable.
  std::vector<double> reach_signal, reach_blind, turn_signal;
  int chemotactic = 0, swims = 0, not_viable = 0;
  Spread signal, blind, turn;
};

struct Robustness {
  std::string key;
  std::uint64_t first_seed = 0;  // perturbation.seed of the first draw
  int draws = 0;
  std::vector<RobustnessLevel> levels;
};

// Throws InputError when the key is not an experiment key, a value does not fit it, the key is
// perturbation.seed (the draws set it), or draws is not in [1, 1000].
void check_robustness_params(const Experiment& e, const RobustnessParams& r);

// Runs the sweep: the assay of `genome` under `e` with key = value and perturbation.seed =
// (e's perturbation.seed) + draw, for every value and draw, in that order. Results do not depend
// on the thread count.
Robustness run_robustness(const Genome& genome, const Experiment& e, const Components& c,
                          std::uint64_t eval_seed, const AssayParams& a, const RobustnessParams& r);

// One line per size: draws, reach with the signal and blind and the turn (mean and range),
// chemotactic and swimming draws.
std::string robustness_table(const Robustness& r);
// One row per size and draw.
std::string robustness_csv(const Robustness& r);
// Two charts side by side, against the size: reach with the signal and blind, and the turn,
// each a line through the means over a band from the smallest to the largest draw.
std::string robustness_svg(const Robustness& r, const std::string& title);

}  // namespace animat
