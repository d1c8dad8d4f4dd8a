#include "engine/body/body_simulation.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <tuple>
#include <utility>

#include <fmt/format.h>

#include "base/input_error.h"
#include "base/rng.h"
#include "engine/body/body_damage.h"
#include "engine/body/body_topology.h"
#include "engine/model/force_laws.h"

namespace animat {
namespace {

constexpr int kBias = static_cast<int>(InputRole::kBias);
constexpr int kFood = static_cast<int>(InputRole::kFood);
// The seed stream of the placement jitter, apart from every stream evolution derives.
constexpr std::uint64_t kPlacementJitter = 0xd1ce0001;
// The seed streams of the perturbations: which cells and springs are damaged, and the noise.
constexpr std::uint64_t kDamage = 0xd1ce0002;
constexpr std::uint64_t kNoise = 0xd1ce0003;
constexpr std::uint64_t kRedraw = 0xd1ce0004;
enum DamageDraw : std::uint64_t { kDeadCells, kBrokenSprings, kFrozenSprings };
enum NoiseStream : std::uint64_t { kSensorNoise, kActuationNoise, kImpulse };

std::pair<double, double> rotated(double x, double y, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return {c * x - s * y, s * x + c * y};
}

}  // namespace

BodySimulation::BodySimulation(const ModelParams& params, std::unique_ptr<PhysicsBackend> world,
                               std::unique_ptr<CellController> controller)
    : params_(params),
      morphogens_(params.development.morphogens),
      own_world_(std::move(world)),
      world_(own_world_.get()),
      controller_(std::move(controller)) {
  const int max_cells = params_.development.max_cells;
  inputs_ = Eigen::MatrixXd::Zero(kNumInputs, max_cells);
  act_.assign(max_cells, 0.0);
  contraction_.assign(max_cells, 0.0);
  smell_.assign(max_cells, 0.0);
  orient_x_.assign(max_cells, 1.0);
  orient_y_.assign(max_cells, 0.0);
  division_prev_.assign(max_cells, 0.0);
  // A planar graph on n points has at most 3n - 6 edges.
  scene_.springs.reserve(3 * max_cells);
  rest_.reserve(3 * max_cells);
}

BodySimulation::BodySimulation(const BodySimulation& from, PhysicsBackend& world, int lane)
    : BodySimulation(from.params_, nullptr, from.controller_->clone()) {
  if (from.scene_.development) throw std::logic_error("a lane of a world takes an adult only");
  world_ = &world;
  lane_ = lane;
  scene_ = from.scene_;
  rest_ = from.rest_;
  act_ = from.act_;
  rest_from_act_ = from.rest_from_act_;
  step_ = from.step_;
  last_division_step_ = from.last_division_step_;
  instability_ = from.instability_;
  food = from.food;
  food_signal = from.food_signal;
  perturbation_ = from.perturbation_;
  perturbed_ = from.perturbed_;
  senses_ = from.senses_;
  dead_ = from.dead_;
  frozen_ = from.frozen_;
  frozen_rest_ = from.frozen_rest_;
  perturbed_at_ = from.perturbed_at_;
  pushed_ = from.pushed_;
}

void BodySimulation::set_scene(const StateView& state) {
  if (!own_world_) throw std::logic_error("a lane of a world keeps its scene");
  world_->set_scene(scene_, state);
}

void BodySimulation::start_zygote() {
  work_.resize(1);
  work_.x.setZero();
  work_.y.setZero();
  work_.vx.setZero();
  work_.vy.setZero();
  controller_->set_num_cells(1);
  build_development_topology(work_, params_.physics, scene_, faces_, walk_chambers());
  rest_ = scene_.rest0;
  rest_from_act_ = false;
  set_scene(work_);
  step_ = 0;
  last_division_step_ = -1;
  instability_.reset();
}

void BodySimulation::start_adult(const BodyState& cells) {
  if (cells.num_cells() > params_.development.max_cells)  // every buffer is sized by it
    throw InputError(fmt::format("a body of {} cells exceeds development.max_cells = {}",
                                 cells.num_cells(), params_.development.max_cells));
  controller_->set_num_cells(cells.num_cells());
  build_adult_topology(cells, scene_, faces_);
  rest_ = scene_.rest0;
  rest_from_act_ = false;
  set_scene(cells);
  step_ = 0;
  last_division_step_ = -1;  // a given body has no divisions, whatever ran before
  instability_.reset();
}

void BodySimulation::mature() {
  work_ = state().copy();
  build_adult_topology(work_, scene_, faces_);
  rest_ = scene_.rest0;
  rest_from_act_ = false;
  set_scene(work_);
}

bool BodySimulation::develop() {
  for (int s = 0; s < params_.development.steps; ++s)
    if (!step()) return false;
  mature();
  return true;
}

void BodySimulation::sense() {
  controller_->set_silent_inputs(sense_inputs());
}

unsigned BodySimulation::sense_inputs() {
  const StateView s = state();
  const int n = scene_.num_cells;
  // food only after development [paper]
  const bool smell = food && food_signal && !scene_.development;
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < kNumMorphogens; ++k)
      inputs_(k, i) = scene_.development ? morphogens_.at(k, s.x[i], s.y[i]) : 0.0;
    inputs_(kBias, i) = 1.0;
  }
  // The food concentration in a loop of its own, which vectorises (square roots and divisions
  // eight cells at a time).
  double* __restrict c = smell_.data();
  if (smell) {
    const double fx = food->x, fy = food->y, range = params_.food.range;
    for (int i = 0; i < n; ++i) {
      const double dx = s.x[i] - fx, dy = s.y[i] - fy;
      c[i] = std::max(0.0, 1.0 - std::sqrt(dx * dx + dy * dy) / range);
    }
  } else {
    std::fill_n(c, n, 0.0);
  }
  if (smell && perturbed_) perturb_signal(c, n);
  for (int i = 0; i < n; ++i) inputs_(kFood, i) = c[i];
  // Told every step (a compare where nothing changed), so a restored snapshot needs no care.
  unsigned silent = smell ? 0u : 1u << kFood;
  if (!scene_.development)
    for (int k = 0; k < kNumMorphogens; ++k) silent |= 1u << k;
  return silent;
}

// A cell whose division output crosses the threshold upward divides: its orientation turns by
// rotation_max (rotate_left - rotate_right) and the daughter is placed along it (off it by the
// seeded jitter, if any), copying the mother's velocity, orientation and concentrations. The
// jitter of the daughter that becomes cell n is drawn from (jitter_seed, n): the same for
// every genome and thread. Edits work_, a copy of the physics state.
bool BodySimulation::divide_cells() {
  const DevelopmentParams& dev = params_.development;
  // At 180 deg exactly pi, the bits of the rule before rotation_max_deg.
  const double rotation_max = dev.rotation_max_deg == 180.0
                                  ? std::numbers::pi
                                  : dev.rotation_max_deg * (std::numbers::pi / 180.0);
  const double jitter = dev.placement_jitter_deg * (std::numbers::pi / 180.0);
  const int n0 = scene_.num_cells;
  int n = n0;
  for (int i = 0; i < n0; ++i) {
    const double d = controller_->output(OutputRole::kDivision, i);
    const bool crossed = division_prev_[i] < dev.division_threshold && d >= dev.division_threshold;
    division_prev_[i] = d;
    if (!crossed || n >= dev.max_cells) continue;
    const double angle = rotation_max * (controller_->output(OutputRole::kRotateLeft, i) -
                                         controller_->output(OutputRole::kRotateRight, i));
    const auto [ox, oy] = rotated(orient_x_[i], orient_y_[i], angle);
    orient_x_[i] = orient_x_[n] = ox;
    orient_y_[i] = orient_y_[n] = oy;
    double px = ox, py = oy;
    if (dev.placement_jitter_deg > 0) {
      Rng rng(derive_seed(kPlacementJitter, {static_cast<std::uint64_t>(dev.jitter_seed),
                                             static_cast<std::uint64_t>(n)}));
      std::tie(px, py) = rotated(ox, oy, jitter * rng.uniform(-1.0, 1.0));
    }
    // Only here, at most max_cells - 1 times per development, does the state grow.
    for (Eigen::ArrayXd* a : {&work_.x, &work_.y, &work_.vx, &work_.vy})
      a->conservativeResize(n + 1);
    work_.x[n] = work_.x[i] + dev.daughter_distance * px;
    work_.y[n] = work_.y[i] + dev.daughter_distance * py;
    work_.vx[n] = work_.vx[i];
    work_.vy[n] = work_.vy[i];
    controller_->set_num_cells(n + 1);
    controller_->copy_cell(i, n);
    division_prev_[n] = d;
    if (dev.reset_division_output) {
      controller_->set_output(OutputRole::kDivision, i, 0.0);
      controller_->set_output(OutputRole::kDivision, n, 0.0);
      division_prev_[i] = division_prev_[n] = 0.0;
    }
    last_division_step_ = step_;
    ++n;
  }
  return n > n0;
}

void BodySimulation::actuate() {
  const std::size_t n = scene_.num_cells;
  const std::span<double> act(act_.data(), n), contraction(contraction_.data(), n);
  controller_->outputs(OutputRole::kExpansion, act);
  controller_->outputs(OutputRole::kContraction, contraction);
  for (std::size_t i = 0; i < n; ++i) act[i] -= contraction[i];
  if (perturbed_) return perturb_actuation();
  world_->set_actuation(lane_, act_);
  rest_from_act_ = true;
}

void BodySimulation::perturb(const PerturbationParams& p, std::uint64_t evaluation_seed) {
  if (scene_.development) throw std::logic_error("perturb: only in the adult");
  perturbation_ = p;
  draws_ = p.redraw ? derive_seed(kRedraw, {static_cast<std::uint64_t>(p.seed), evaluation_seed})
                    : static_cast<std::uint64_t>(p.seed);
  perturbed_ = p.any();
  if (!perturbed_) return;
  perturbed_at_ = step_;
  if (p.impulse > 0) pushed_ = state().copy();  // sized once: a push allocates nothing
  const int n = scene_.num_cells;
  const auto draw = [&](std::span<const int> named, int k, int count, DamageDraw what) {
    Rng rng(derive_seed(kDamage, {draws_, what}));
    return damaged_indices(named, k, count, rng);
  };
  // The outline of the body as grown, before any spring breaks.
  senses_.assign(n, p.sensing == Sensing::kSurface ? 0.0 : 1.0);
  if (p.sensing == Sensing::kSurface)
    for (int e : scene_.outline) senses_[scene_.springs[e].a] = senses_[scene_.springs[e].b] = 1.0;
  dead_.assign(n, 0);
  for (int i : draw(p.dead_cell_list, p.dead_cells, n, kDeadCells)) dead_[i] = 1, senses_[i] = 0.0;
  rest_lengths();  // rest_ now holds the rest lengths of this step
  // The named frozen springs by their index once the broken ones are gone.
  std::vector<int> named_frozen = p.frozen_spring_list;
  if (p.broken_springs > 0 || !p.broken_spring_list.empty()) {
    const std::vector<int> broken =
        draw(p.broken_spring_list, p.broken_springs, scene_.num_springs(), kBrokenSprings);
    named_frozen = surviving_indices(named_frozen, broken);
    break_springs(scene_, rest_, broken);
    const BodyState s = state().copy();
    set_scene(s);
  }
  world_->set_rest_lengths(lane_, rest_);
  frozen_ = draw(named_frozen, p.frozen_springs, scene_.num_springs(), kFrozenSprings);
  frozen_rest_.clear();
  for (int e : frozen_) frozen_rest_.push_back(rest_[e]);
}

void BodySimulation::perturb_signal(double* c, int n) const {
  if (perturbation_.distractor > 0) {  // its signal adds to the food's
    const StateView s = state();
    const double fx = food->decoy_x, fy = food->decoy_y, range = params_.food.range;
    for (int i = 0; i < n; ++i) {
      const double dx = s.x[i] - fx, dy = s.y[i] - fy;
      c[i] += perturbation_.distractor * std::max(0.0, 1.0 - std::sqrt(dx * dx + dy * dy) / range);
    }
  }
  for (int i = 0; i < n; ++i) c[i] *= senses_[i];
  if (perturbation_.sensor_noise > 0)
    for (int i = 0; i < n; ++i)
      c[i] = std::max(0.0, c[i] * (1.0 + perturbation_.sensor_noise * noise(kSensorNoise, i)));
}

void BodySimulation::perturb_actuation() {
  const int n = scene_.num_cells;
  for (int i = 0; i < n; ++i) {
    if (dead_[i]) {
      act_[i] = 0.0;
    } else if (perturbation_.actuation_noise > 0) {
      // Within e - c's range, so a rest length stays within (1 +- 2 A_max) L0.
      act_[i] = std::clamp(act_[i] + perturbation_.actuation_noise * noise(kActuationNoise, i),
                           -1.0, 1.0);
    }
  }
  if (frozen_.empty()) {
    world_->set_actuation(lane_, act_);
    rest_from_act_ = true;
    return;
  }
  rest_.resize(scene_.springs.size());  // within the capacity reserved: no allocation
  actuated_rest_lengths(scene_, act_, params_.physics, rest_);
  for (std::size_t k = 0; k < frozen_.size(); ++k) rest_[frozen_[k]] = frozen_rest_[k];
  world_->set_rest_lengths(lane_, rest_);
  rest_from_act_ = false;
}

double BodySimulation::noise(std::uint64_t stream, int cell) const {
  const std::uint64_t fx = food ? std::bit_cast<std::uint64_t>(food->x) : 0;
  const std::uint64_t fy = food ? std::bit_cast<std::uint64_t>(food->y) : 0;
  Rng rng(derive_seed(kNoise, {stream, draws_, fx, fy, static_cast<std::uint64_t>(step_),
                               static_cast<std::uint64_t>(cell)}));
  return rng.normal();
}

void BodySimulation::push() {
  const std::uint64_t fx = food ? std::bit_cast<std::uint64_t>(food->x) : 0;
  const std::uint64_t fy = food ? std::bit_cast<std::uint64_t>(food->y) : 0;
  Rng rng(derive_seed(kNoise, {kImpulse, draws_, fx, fy, static_cast<std::uint64_t>(step_)}));
  const double angle = rng.uniform(0.0, 2.0 * std::numbers::pi);
  const StateView now = state();
  pushed_.x = now.x;
  pushed_.y = now.y;
  pushed_.vx = now.vx + perturbation_.impulse * std::cos(angle);
  pushed_.vy = now.vy + perturbation_.impulse * std::sin(angle);
  world_->set_state(lane_, pushed_);
}

std::span<const double> BodySimulation::rest_lengths() const {
  if (rest_from_act_) {
    rest_.resize(scene_.springs.size());
    actuated_rest_lengths(scene_, act_, params_.physics, rest_);
    rest_from_act_ = false;
  }
  return rest_;
}

bool BodySimulation::step() {
  if (!own_world_) throw std::logic_error("a lane steps with its world");
  if (!begin_step()) return false;
  world_->step();
  return end_step();
}

bool BodySimulation::begin_step() {
  if (instability_) return false;
  if (perturbed_ && perturbation_.impulse > 0 && step_ > perturbed_at_ &&
      (step_ - perturbed_at_) % perturbation_.impulse_every == 0)
    push();
  sense();
  // Without exchange the controller is told of no spring to exchange products along.
  const bool exchange = !perturbed_ || perturbation_.exchange;
  controller_->step(step_, inputs_,
                    exchange ? std::span<const Edge>(scene_.springs) : std::span<const Edge>());
  if (scene_.development) {
    work_ = state().copy();
    const bool divided = divide_cells();
    // The Gabriel graph, every step; the rest only when it or the cells changed.
    bool changed = true;
    if (params_.skips.reuse_topology)
      changed = update_development_topology(work_, params_.physics, scene_, faces_, gabriel_,
                                            walk_chambers()) ||
                divided;
    else
      build_development_topology(work_, params_.physics, scene_, faces_, walk_chambers());
    if (changed) {
      rest_ = scene_.rest0;
      rest_from_act_ = false;
      set_scene(work_);
    }
  } else {
    actuate();
  }
  return true;
}

bool BodySimulation::end_step() {
  if (auto bad = check_stability(state(), params_.guard, step_)) instability_ = bad;
  if (perturbed_ && food) {  // moving food (perturbation.food_speed; else its velocity is 0)
    food->x += food->vx;
    food->y += food->vy;
  }
  ++step_;
  if (on_step) on_step(*this);
  return !instability_;
}

SimulationSnapshot BodySimulation::snapshot() const {
  const std::span<const double> rest = rest_lengths();
  return {state().copy(), std::shared_ptr<const CellController>(controller_->clone()),
          std::vector<double>(rest.begin(), rest.end()), step_};
}

void BodySimulation::run_controller_ahead(
    int steps, const std::function<bool(const CellController&)>& after_step) {
  if (scene_.development || food)
    throw std::logic_error("run_controller_ahead: only in the adult without food");
  const std::unique_ptr<CellController> ahead = controller_->clone();
  ahead->set_silent_inputs(sense_inputs());  // the inputs of every one of these steps
  for (int s = 0; s < steps; ++s) {
    ahead->step(step_ + s, inputs_, scene_.springs);
    if (!after_step(*ahead)) return;
  }
}

void BodySimulation::restore(const SimulationSnapshot& snap) {
  controller_ = snap.controller->clone();
  rest_ = snap.rest;
  rest_from_act_ = false;
  world_->set_state(lane_, snap.state);
  world_->set_rest_lengths(lane_, rest_);
  step_ = snap.step;
  instability_.reset();
}

}  // namespace animat
