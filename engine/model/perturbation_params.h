// Perturbations of the adult in the food tests (tests 2-5), beyond the paper: what a body's
// chemotaxis survives. Test 1, which sets the main axis and the food placements, runs
// unperturbed. Every key is off by default and then left out of an experiment's hash, so an
// experiment without the section is the same experiment, to the bit.
#pragma once

#include <cstdint>
#include <vector>

namespace animat {

enum class Sensing : std::uint8_t {
  kAll,      // every cell senses the food [paper]
  kSurface,  // only the cells on the adult's outline; the others read 0
};

struct PerturbationParams {
  Sensing sensing = Sensing::kAll;
  bool exchange = true;
  int frozen_springs = 0;
  int broken_springs = 0;
  int dead_cells = 0;
  int seed = 0;
  double sensor_noise = 0.0;
  double actuation_noise = 0.0;
  double impulse = 0.0;      // u/step
  int impulse_every = 1000;  // steps
  // Named damage, by index in the adult as grown, besides the counts drawn from seed.
  std::vector<int> broken_spring_list;
  std::vector<int> frozen_spring_list;
  std::vector<int> dead_cell_list;
  double distractor = 0.0;        // of the food's signal
  double food_speed = 0.0;        // u/step
  double food_direction_deg = 0;  // deg from the main axis, positive away from it
  bool redraw = false;  // the draws also from the evaluation's seed: new in every evaluation

  // Whether any perturbation acts (off: the food tests run the unperturbed code).
  bool any() const {
    return sensing != Sensing::kAll || !exchange || frozen_springs > 0 || broken_springs > 0 ||
           dead_cells > 0 || sensor_noise > 0 || actuation_noise > 0 || impulse > 0 ||
           !broken_spring_list.empty() || !frozen_spring_list.empty() || !dead_cell_list.empty() ||
           distractor > 0 || food_speed > 0;
  }

  template <typename Keys>
  void describe(Keys& k) {
    k.added_choice("sensing", sensing, Sensing::kAll, {"all", "surface"},
                   "which cells sense the food: all [paper], or only the outline cells of the "
                   "adult (the others read 0 and learn of the food through diffusive products)");
    k.added("exchange", exchange, true, "",
            "diffusive products move between cells along the springs (false: each cell keeps "
            "its own)");
    // A planar graph of 32 cells has at most 90 springs.
    k.added("frozen_springs", frozen_springs, 0, "springs",
            "this many springs, drawn from seed, keep the rest length they had at the end of "
            "test 1 (at most all)",
            0, 90);
    k.added("broken_springs", broken_springs, 0, "springs",
            "this many springs, drawn from seed, are removed at the end of test 1; a chamber "
            "with a broken wall holds no pressure (at most all)",
            0, 90);
    k.added("dead_cells", dead_cells, 0, "cells",
            "this many cells, drawn from seed, neither sense the food nor actuate; their mass "
            "and springs stay (at most all)",
            0, 32);
    k.added("seed", seed, 0, "", "seed of the damaged springs and cells and of the noise", 0,
            2147483647);
    k.added("redraw", redraw, false, "",
            "draw the damaged springs and cells, the noise and the pushes from seed and the "
            "evaluation's seed, so each evaluation (each generation of a run) meets a new "
            "damage; false: from seed alone, the same for every evaluation of a body");
    k.added("sensor_noise", sensor_noise, 0.0, "of the signal",
            "each cell's food signal times (1 + this x a standard normal), per cell and step, "
            "never below 0",
            0, 100);
    k.added("actuation_noise", actuation_noise, 0.0, "of e - c",
            "this x a standard normal added to each cell's actuation e - c, per cell and step", 0,
            10);
    k.added("impulse", impulse, 0.0, "u/step",
            "a push: every impulse_every steps of a food test each cell's velocity changes by "
            "this much, all in one direction drawn from seed",
            0, 10);
    k.added("impulse_every", impulse_every, 1000, "steps", "steps between two pushes", 1, 1000000);
    k.added("broken_spring_list", broken_spring_list, std::vector<int>{}, "",
            "these springs (indices of the adult as grown; an index the body lacks is ignored) "
            "are removed too, besides broken_springs drawn from the others",
            0, 89);
    k.added("frozen_spring_list", frozen_spring_list, std::vector<int>{}, "",
            "these springs (indices of the adult as grown) keep their rest length too, besides "
            "frozen_springs drawn from the others",
            0, 89);
    k.added("dead_cell_list", dead_cell_list, std::vector<int>{}, "",
            "these cells (indices of the adult) are dead too, besides dead_cells drawn from the "
            "others",
            0, 31);
    k.added("distractor", distractor, 0.0, "of the food's signal",
            "a second particle at the food's mirror image across the main axis emits the signal "
            "times this and gives no reward (the two signals add)",
            0, 10);
    k.added("food_speed", food_speed, 0.0, "u/step",
            "the food particle moves this far each step of a food test, in a straight line", 0, 1);
    k.added("food_direction_deg", food_direction_deg, 0.0, "deg",
            "the food's direction of motion from the main axis ahead, positive away from the "
            "axis (mirrored for the right side): 0 flees ahead, -90 crosses the axis",
            -180, 180);
  }
};

}  // namespace animat
