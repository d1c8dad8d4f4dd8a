// One individual's evaluation (docs/model.md sections 10-13): viability checks at the cheapest
// point (decoded GRN -> end of development -> test 1), then the food tests from one snapshot, and
// the fitness of Eq. 1. Locomotion-only experiments stop after test 1.
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "engine/config/experiment.h"
#include "engine/evaluation/components.h"
#include "engine/evaluation/evaluation_food.h"
#include "engine/evaluation/evaluation_observer.h"
#include "engine/evaluation/experiment_scene.h"
#include "genome/genome.h"

namespace animat {

// Backend, controller and task from the experiment's parts (configured once per run). `seed`
// places the food particles (derived per run, generation and individual by the GA). An
// observer sees every phase and step (a replay); it does not change the result.
Evaluation evaluate(const Genome& genome, const Experiment& e, const Parts& parts,
                    std::uint64_t seed, EvaluationObserver* observer = nullptr);
// The same with the parts configured for this one evaluation.
Evaluation evaluate(const Genome& genome, const Experiment& e, const Components& c,
                    std::uint64_t seed, EvaluationObserver* observer = nullptr);

}  // namespace animat
