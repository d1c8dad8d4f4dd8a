#include "engine/evaluation/evaluator.h"

#include <algorithm>
#include <array>
#include <optional>

#include <fmt/format.h>

#include "engine/evaluation/body_shape.h"
#include "engine/evaluation/evaluation_food_tests.h"
#include "engine/evaluation/evaluation_locomotion.h"
#include "genome/grn_viability.h"

namespace animat {
namespace {

constexpr const char* kNoActuation = "(iii) expansion and contraction never vary";

// One evaluation in its named steps (docs/model.md sections 10-11). Each step returns false
// where the evaluation ends; a failed viability check ends it unless skips.viability_early_out
// is off, when the rest still runs (to measure the saving) and the individual stays non-viable.
class EvaluationRun {
 public:
  EvaluationRun(const Genome& genome, const Experiment& e, const Parts& parts, std::uint64_t seed,
                EvaluationObserver* observer)
      : genome_(genome), e_(e), p_(e.model), parts_(parts), seed_(seed), observer_(observer) {}

  Evaluation run() {
    if (!network_viable()) return result();
    failed_before_development_ = !ev_.reason.empty();
    sim_.emplace(p_, parts_.backend(), parts_.controller(genome_));
    LocomotionResult test1;
    if (!develop() || !actuation_precheck() || !locomotion_test(test1)) return result();
    if (parts_.task().food_tests > 0 && !food_tests(test1)) return result();
    const bool viable = ev_.reason.empty();
    result();
    if (viable) ev_.fitness = parts_.task().fitness(ev_);
    return ev_;
  }

 private:
  // Records the first reason; whether the evaluation ends here.
  bool failed(std::string why) {
    if (ev_.reason.empty()) ev_.reason = std::move(why);
    return p_.skips.viability_early_out;
  }
  Evaluation result() {
    if (failed_before_development_) ev_.cells = 0;  // an early-out run never knew the cell count
    if (ev_.reason.empty()) {
      ev_.viable = true;
      ev_.fitness = 0.0;
    } else {  // what a non-viable individual keeps, however far it was simulated
      ev_.displacement = 0.0;
      ev_.remaining = {};
      ev_.food_steps = {};
    }
    return ev_;
  }
  // The observer's view: each phase opened at its first state and closed with its outcome.
  void begin(std::string_view name) {
    if (observer_) observer_->begin_phase(name, *sim_, nullptr);
  }
  void end(std::string_view summary) {
    if (observer_) observer_->end_phase(*sim_, summary);
  }

  // (i) is a property of the genome's network: a prescribed controller reads no genome.
  bool network_viable() {
    return !(e_.scene.controller == "grn" && !has_input_output_paths(decode(genome_, p_.grn)) &&
             failed("(i) no path from an input to the division and actuation outputs"));
  }

  // Development from the zygote, or a given adult body (no development, no (ii)); the cell count
  // and (ii).
  bool develop() {
    BodySimulation& sim = *sim_;
    const bool grows = e_.scene.start == SceneStart::kZygote;
    if (grows)
      sim.start_zygote();
    else
      sim.start_adult(scene_body(e_));
    if (observer_)
      sim.on_step = [observer = observer_](const BodySimulation& s) { observer->after_step(s); };
    if (grows) begin("development");
    const bool developed = !grows || sim.develop();
    ev_.simulated_steps = sim.steps_done();
    ev_.cells = sim.num_cells();
    const BodyShape shape = body_shape(sim.state(), sim.scene().num_chambers());
    ev_.chambers = shape.chambers;
    ev_.line = shape.kind == ShapeClass::kLine;
    if (!developed) {
      failed("unstable in development: " + sim.instability()->describe());
      end(ev_.reason);
      return false;
    }
    if (grows)
      end(fmt::format("{} cells, last division at step {}", ev_.cells, sim.last_division_step()));
    if (ev_.cells < p_.tests.min_cells &&
        failed(fmt::format("{} cells, fewer than tests.min_cells", ev_.cells)))
      return false;
    return !(grows && !development_settled(sim, p_) &&
             failed(fmt::format("(ii) division at step {}", sim.last_division_step())));
  }

  // (iii) before the physics of test 1 when early-outs are on: the same verdict, and a body that
  // never actuates costs controller steps only.
  bool actuation_precheck() {
    return !(p_.skips.viability_early_out && p_.skips.actuation_precheck &&
             !outputs_vary_in_locomotion_test(*sim_, p_) && failed(kNoActuation));
  }

  bool locomotion_test(LocomotionResult& test1) {
    begin("test 1");
    test1 = run_locomotion_test(*sim_, p_);
    ev_.simulated_steps += p_.tests.locomotion_steps;
    if (test1.instability) {
      failed("unstable in test 1: " + test1.instability->describe());
      end(ev_.reason);
      return false;
    }
    end(fmt::format("displacement {:.4g} u", test1.displacement));
    if (!test1.outputs_vary && failed(kNoActuation)) return false;
    ev_.displacement = test1.displacement;
    return true;
  }

  // Tests 2-5 from the end of test 1, the body perturbed as the experiment asks.
  bool food_tests(const LocomotionResult& test1) {
    BodySimulation& sim = *sim_;
    sim.perturb(p_.perturbation, seed_);
    const SimulationSnapshot end_of_test1 = sim.snapshot();
    const int tests = std::min(parts_.task().food_tests, kNumFoodTests);
    std::array<FoodPlacement, kNumFoodTests> placed;
    for (int n = 0; n < tests; ++n) {
      Rng rng(derive_seed(seed_, {static_cast<std::uint64_t>(n)}));
      placed[n] = place_food(end_of_test1.state, test1, n, p_, rng);
    }
    bool stopped = false;
    FoodTestHooks hooks;
    if (observer_) {
      hooks.begin = [&](int n, const BodySimulation& at) {
        observer_->begin_phase(fmt::format("test {}", n + 2), at, &placed[n].food);
      };
      hooks.after_step = [observer = observer_](const BodySimulation& s) {
        observer->after_step(s);
      };
    }
    hooks.finish = [&](int n, const BodySimulation& at, const FoodTestResult& r) {
      const auto close = [&](std::string_view summary) {
        if (observer_) observer_->end_phase(at, summary);
      };
      ev_.simulated_steps += r.simulated;
      if (r.instability) {
        failed(fmt::format("unstable in test {}: {}", n + 2, r.instability->describe()));
        close(ev_.reason);
        stopped = true;
        return false;
      }
      if (!placed[n].clear)
        close(fmt::format("every placement touched the body: not reached, {:.4g} u", r.remaining));
      else
        close(r.reached
                  ? fmt::format("reached food after {} steps", r.steps)
                  : fmt::format("food not reached in {} steps, {:.4g} u from the centre of mass",
                                r.steps, r.remaining));
      ev_.remaining[n] = r.remaining;
      ev_.food_steps[n] = r.steps;
      return true;
    };
    run_food_tests(sim, end_of_test1, std::span(placed.data(), tests), p_, p_.physics.batch_lanes,
                   hooks);
    return !stopped;
  }

  const Genome& genome_;
  const Experiment& e_;
  const ModelParams& p_;
  const Parts& parts_;
  std::uint64_t seed_;
  EvaluationObserver* observer_;
  Evaluation ev_;
  bool failed_before_development_ = false;
  std::optional<BodySimulation> sim_;
};

}  // namespace

Evaluation evaluate(const Genome& genome, const Experiment& e, const Components& c,
                    std::uint64_t seed, EvaluationObserver* observer) {
  return evaluate(genome, e, *c.parts(e), seed, observer);
}

Evaluation evaluate(const Genome& genome, const Experiment& e, const Parts& parts,
                    std::uint64_t seed, EvaluationObserver* observer) {
  return EvaluationRun(genome, e, parts, seed, observer).run();
}

}  // namespace animat
