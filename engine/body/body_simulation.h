// One animat in its environment: the per-step pipeline of docs/model.md sections 3-9,
//   sense inputs -> controller (GRN step, diffusion) -> division and rotation (development)
//   or rest-length actuation (adult) -> physics step -> instability guard,
// over any physics backend and any cell controller.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "engine/model/body_scene.h"
#include "engine/model/cell_controller.h"
#include "engine/model/instability_guard.h"
#include "engine/model/model_params.h"
#include "engine/model/physics_backend.h"
#include "engine/model/sense_morphogens.h"
#include "engine/topology/topology_faces.h"

namespace animat {

struct FoodParticle {
  double x = 0.0, y = 0.0;              // u
  double vx = 0.0, vy = 0.0;            // u/step: moving food (perturbation.food_speed)
  double decoy_x = 0.0, decoy_y = 0.0;  // u: the distractor (perturbation.distractor)
};

// Everything needed to rerun from a point: tests 2-5 restart from the end of test 1.
struct SimulationSnapshot {
  BodyState state;
  std::shared_ptr<const CellController> controller;
  std::vector<double> rest;
  int step = 0;
};

class BodySimulation {
 public:
  // A simulation in a world of its own (one lane).
  BodySimulation(const ModelParams& params, std::unique_ptr<PhysicsBackend> world,
                 std::unique_ptr<CellController> controller);
  // The adult `from` (its scene, controller and step count, not its hooks) as lane `lane` of
  // `world`, whose scene the caller has set to the adult's: the lanes of one world step
  // together (begin_step, world.step(), end_step).
  BodySimulation(const BodySimulation& from, PhysicsBackend& world, int lane);

  // One cell at the origin, developing (its orientation is +x).
  void start_zygote();
  // An adult body at the given positions, matured at once (no development).
  void start_adult(const BodyState& cells);
  // Freezes topology, sets L0 and chambers: the end of development.
  void mature();
  // Runs the development steps of the parameters, then matures; false if the guard stopped it.
  bool develop();

  // The perturbations of `p` (engine/model/perturbation_params.h) from now on, in the adult: the
  // damage drawn from p.seed (and evaluation_seed with p.redraw) and done at once (springs
  // broken, frozen at their rest length of now; dead cells), the rest acting every step.
  // Evaluations call it at the end of test 1, before the snapshot the food tests start from.
  // Nothing changes where p is all off.
  void perturb(const PerturbationParams& p, std::uint64_t evaluation_seed = 0);

  // One simulation step of a simulation in a world of its own. Returns false (and does nothing)
  // once the guard has stopped the run.
  bool step();
  // step() in its two halves around the physics, for the lanes of one world stepped at once:
  // begin_step senses, steps the controller and actuates (false, doing nothing, once the guard
  // has stopped the run); end_step runs the guard after the physics.
  bool begin_step();
  bool end_step();

  std::optional<FoodParticle> food;
  // False: the particle is there (it can be reached) but the cells sense nothing of it, the
  // food input held at 0 (the assay's blind control).
  bool food_signal = true;
  // Called after every step when set (a replay recorder); evolution leaves it empty.
  std::function<void(const BodySimulation&)> on_step;

  bool developing() const { return scene_.development; }
  int num_cells() const { return scene_.num_cells; }
  int steps_done() const { return step_; }
  int last_division_step() const { return last_division_step_; }
  const BodyScene& scene() const { return scene_; }
  StateView state() const { return world_->state(lane_); }
  const CellController& controller() const { return *controller_; }
  const PhysicsBackend& world() const { return *world_; }
  // u, the current rest length of every spring.
  std::span<const double> rest_lengths() const;
  const std::optional<Instability>& instability() const { return instability_; }

  SimulationSnapshot snapshot() const;
  void restore(const SimulationSnapshot& snap);

  // Steps a copy of the controller through the next `steps` steps, as step() would, leaving the
  // simulation as it is. Only in the adult without food: every input is constant there (no
  // morphogens, the bias, no food signal), so the controller's future does not depend on the
  // physics. `after_step` sees the copy after each step; returning false stops.
  void run_controller_ahead(int steps,
                            const std::function<bool(const CellController&)>& after_step);

 private:
  bool walk_chambers() const { return !params_.skips.chambers_only_in_adult; }
  void set_scene(const StateView& state);  // the scene_ of now, in the world of its own
  void sense();
  unsigned sense_inputs();  // fills inputs_; returns the silent inputs (a bit per input)
  bool divide_cells();      // whether a cell divided
  void actuate();
  void perturb_signal(double* c, int n) const;  // sensing mask and sensor noise
  void perturb_actuation();                     // dead cells, actuation noise, frozen springs
  // A standard normal draw of `cell` at this step, from perturbation.seed and the food
  // particle (one stream per food test): the same for every lane, thread and batch width.
  double noise(std::uint64_t stream, int cell) const;
  void push();  // perturbation.impulse, at this step

  ModelParams params_;
  MorphogenSources morphogens_;
  std::unique_ptr<PhysicsBackend> own_world_;  // null for a lane of another's world
  PhysicsBackend* world_;
  int lane_ = 0;
  std::unique_ptr<CellController> controller_;
  BodyScene scene_;
  BodyFaces faces_;            // face-walk work space, reused every development step
  std::vector<Edge> gabriel_;  // the Gabriel graph of this step (work space)
  BodyState work_;             // state being edited by divisions
  Eigen::MatrixXd inputs_;     // kNumInputs x max cells
  // u, rest length of every spring; in the adult computed from act_ only when asked for (the
  // backend takes the actuation itself).
  mutable std::vector<double> rest_;
  mutable bool rest_from_act_ = false;
  std::vector<double> act_;                  // e - c of every cell
  std::vector<double> contraction_;          // c of every cell (work space of actuate)
  std::vector<double> smell_;                // food input of every cell (work space of sense)
  std::vector<double> orient_x_, orient_y_;  // unit orientation of every cell (development)
  std::vector<double> division_prev_;        // division output at the previous step
  int step_ = 0;
  int last_division_step_ = -1;
  std::optional<Instability> instability_;
  PerturbationParams perturbation_;  // what perturb() set (all off before)
  std::uint64_t draws_ = 0;          // the seed of the damage, the noise and the pushes
  bool perturbed_ = false;           // any of it acts
  std::vector<double> senses_;       // 1 where a cell senses the food, 0 where not
  std::vector<char> dead_;           // cells that neither sense nor actuate
  std::vector<int> frozen_;          // springs whose rest length stays frozen_rest_
  std::vector<double> frozen_rest_;  // u
  int perturbed_at_ = 0;             // the step perturb() was called at (pushes count from it)
  BodyState pushed_;                 // work space of push()
};

}  // namespace animat
