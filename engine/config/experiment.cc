#include "engine/config/experiment.h"

#include <fmt/format.h>

#include "base/atomic_file.h"
#include "base/input_error.h"
#include "base/yaml_reader.h"

namespace animat {
namespace {

constexpr double kInf = 1e300;

template <typename E>
EnumBinding enum_binding(E& field, std::vector<std::string> names) {
  return {std::move(names), [&field] { return static_cast<int>(field); },
          [&field](int v) { field = static_cast<E>(v); }};
}

void add_model(ConfigSchema& s, ModelParams& m) {
  PhysicsParams& p = m.physics;
  s.section("physics", "physics of the body (docs/model.md sections 3-9)");
  s.add({"physics.cell_mass", "mass", "mass of a cell", &p.cell_mass, 1e-9, kInf});
  s.add({"physics.cell_radius", "u", "cell radius; a developing spring's rest length is 2 r",
         &p.cell_radius, 1e-9, kInf});
  s.add({"physics.spring_k", "force / u",
         "spring stiffness; stiffer holds shape but needs more sub-steps", &p.spring_k, 0, kInf});
  s.add({"physics.spring_c", "force / (u/step)", "spring damping along the edge", &p.spring_c, 0,
         kInf});
  s.add({"physics.drag_tangential", "force / (u (u/step)^2)",
         "d_T, fluid drag along outline edges [paper: d_N = 200 d_T]", &p.drag_tangential, 0,
         kInf});
  s.add({"physics.drag_normal", "force / (u (u/step)^2)",
         "d_N, fluid drag across outline edges; larger = more thrust, slower motion",
         &p.drag_normal, 0, kInf});
  s.add({"physics.dev_drag", "force / (u/step)^2", "intracellular drag during development only",
         &p.dev_drag, 0, kInf});
  s.add({"physics.pressure_k", "force / u", "chamber pressure per unit relative area deficit",
         &p.pressure_k, 0, kInf});
  s.add({"physics.actuation_max", "", "A_max: L_rest = (1 + A_max (e1 + e2 - c1 - c2)) L0 [paper]",
         &p.actuation_max, 0, 0.25});
  s.add({"physics.integrator", "", "native time integrator",
         enum_binding(p.integrator, {"semi_implicit_euler", "velocity_verlet", "rk4"})});
  s.add({"physics.substeps", "", "native integration sub-steps per step (h = 1 / substeps)",
         &p.substeps, 1, 4096});
  s.add({"physics.drag_solve.mode", "",
         "semi-implicit drag: cell_blocks (cheapest) or coupled (converges smoothly)",
         enum_binding(p.drag_solve.mode, {"cell_blocks", "coupled"})});
  s.add({"physics.drag_solve.tolerance", "",
         "relative residual at which the coupled drag solve stops", &p.drag_solve.tolerance, 1e-16,
         1});
  s.add({"physics.drag_solve.max_iterations", "",
         "cap on conjugate-gradient iterations per sub-step", &p.drag_solve.max_iterations, 1,
         10000});
  s.section("physics.box2d", "Box2D backend only");
  s.add({"physics.box2d.meters_per_unit", "m / u",
         "scale to Box2D metres, chosen for b2_linearSlop and b2_maxTranslation",
         &p.box2d.meters_per_unit, 1e-6, 1e3});
  s.add({"physics.box2d.velocity_iterations", "", "Box2D velocity iterations per Step",
         &p.box2d.velocity_iterations, 1, 1000});
  s.add({"physics.box2d.position_iterations", "", "Box2D position iterations per Step",
         &p.box2d.position_iterations, 0, 1000});
  s.add({"physics.box2d.substeps", "",
         "Box2D Steps per step (drag is explicit there: needs more than native)", &p.box2d.substeps,
         1, 4096});

  GrnParams& g = m.grn;
  s.section("grn", "gene regulatory network (docs/model.md section 2)");
  s.add({"grn.affinity_max", "", "largest |weight|, when two coordinate points coincide",
         &g.affinity_max, 0, kInf});
  s.add({"grn.affinity_distance", "coordinate units",
         "distance beyond which affinity is 0; larger = denser networks", &g.affinity_distance,
         1e-9, kInf});
  s.add({"grn.dt", "steps", "GRN integration step; larger reacts faster, less smoothly", &g.dt,
         1e-9, 1});
  s.add({"grn.decay", "1 / time", "spontaneous degradation rate lambda", &g.decay, 0, kInf});
  s.add({"grn.tf_max", "", "max concentration of a transcription factor [paper]", &g.tf_max, 1e-9,
         kInf});
  s.add({"grn.diffusive_max", "", "max concentration of a diffusive product [paper]",
         &g.diffusive_max, 1e-9, kInf});
  s.add({"grn.output_max", "", "max concentration of an output", &g.output_max, 1e-9, kInf});

  DevelopmentParams& d = m.development;
  s.section("development", "growth from one cell (docs/model.md section 4)");
  s.add(
      {"development.steps", "steps", "development steps before maturation", &d.steps, 0, 1000000});
  s.add({"development.max_cells", "cells", "hard cell limit [paper: 32]", &d.max_cells, 1, 32});
  s.add({"development.division_threshold", "",
         "a cell divides when its division output crosses this upward", &d.division_threshold, 0,
         1});
  s.add({"development.reset_division_output", "",
         "reset mother's and daughter's division output to 0 after a division",
         &d.reset_division_output});
  s.add({"development.daughter_distance", "u",
         "where the daughter is placed along the orientation (< 2 r)", &d.daughter_distance, 1e-9,
         kInf});
  s.add({"development.morphogens.source_radius", "u", "distance of the sources from the zygote",
         &d.morphogens.source_radius, 0, kInf});
  s.add({"development.morphogens.angles_deg", "degrees", "directions of the three sources",
         std::span<double>(d.morphogens.angles_deg), -360, 360});
  s.add({"development.morphogens.range", "u", "distance at which a morphogen reaches 0",
         &d.morphogens.range, 1e-9, kInf});

  s.add({"diffusion.rate", "1 / step",
         "D: flux D (c_j - c_i) per spring; stable while D * max degree < 0.5", &m.diffusion.rate,
         0, 0.5});
  s.add({"food.range", "u", "c_food = max(0, 1 - distance / range) [paper]", &m.food.range, 1e-9,
         kInf});
  s.section("tests", "evaluation tests (docs/model.md section 10) and viability (section 11)");
  s.add({"tests.locomotion_steps", "steps", "test 1: free swimming without food [paper]",
         &m.tests.locomotion_steps, 1, 10000000});
  s.add({"tests.heading_window", "steps",
         "the main axis is the direction of motion over these last steps [paper]",
         &m.tests.heading_window, 1, 10000000});
  s.add({"tests.settle_steps", "steps",
         "viability (ii): no division in these last steps of development [paper]",
         &m.tests.settle_steps, 0, 10000000});
  s.add({"tests.min_output_variation", "",
         "viability (iii): some cell's expansion or contraction varies more than this",
         &m.tests.min_output_variation, 0, 1});
  s.add({"tests.min_cells", "cells",
         "viability: bodies with fewer cells are not viable (below 3 nothing swims)",
         &m.tests.min_cells, 1, 32});
  s.add({"tests.food_steps", "steps", "tests 2-5 end here at the latest [paper]",
         &m.tests.food_steps, 1, 10000000});
  s.add({"tests.food_angle_min_deg", "degrees", "food at least this far off the main axis",
         &m.tests.food_angle_min_deg, 0, 180});
  s.add({"tests.food_angle_max_deg", "degrees", "and at most this far [paper: 30-90]",
         &m.tests.food_angle_max_deg, 0, 180});
  s.add({"tests.food_distance_min", "u", "food distance from the centre of mass, from",
         &m.tests.food_distance_min, 0, kInf});
  s.add(
      {"tests.food_distance_max", "u", "to [paper: 200-400]", &m.tests.food_distance_max, 0, kInf});
  s.add({"tests.food_radius", "u", "reached when a cell's circle touches a particle this big",
         &m.tests.food_radius, 0, kInf});
  s.section("fitness", "Eq. 1: f = d / c_m + sum_n (1 - d_n / c_f + s_r (1 - t_n / t_max))");
  s.add({"fitness.c_m", "u", "displacement worth one test term", &m.fitness.c_m, 1e-9, kInf});
  s.add({"fitness.c_f", "u", "[paper: 400]", &m.fitness.c_f, 1e-9, kInf});
  s.add({"fitness.t_max", "steps", "[paper: 15000]", &m.fitness.t_max, 1e-9, kInf});
  s.add({"fitness.s_r", "", "weight of reaching food fast [paper: 4]", &m.fitness.s_r, 0, kInf});
  s.section("guard", "bounds that stop an unstable simulation (non-viable individual)");
  s.add({"guard.max_speed", "u/step", "any cell faster than this", &m.guard.max_speed, 1e-9, kInf});
  s.add({"guard.max_extent", "u", "any cell farther than this from the centre of mass",
         &m.guard.max_extent, 1e-9, kInf});
}

void add_scene(ConfigSchema& s, SceneParams& sc) {
  s.section("scene", "how the body starts and what drives it");
  s.add({"scene.start", "", "zygote: develop from one cell; body: an adult body at once",
         enum_binding(sc.start, {"zygote", "body"})});
  s.add({"scene.body", "", "animat-body file (relative to this file); empty: use rows", &sc.body});
  s.add({"scene.rows", "cells", "cells per row along +x, each row centred on the x axis", &sc.rows,
         1, 32});
  s.add({"scene.row_spacing", "u", "distance between neighbouring cells of the rows body",
         &sc.row_spacing, 1e-9, kInf});
  s.add({"scene.controller", "",
         "controller plugin: grn (the genome's GRN) or waveform (prescribed)", &sc.controller});
  s.add({"scene.genome", "", "animat-genome file (relative to this file)", &sc.genome});
  WaveformParams& w = sc.waveform;
  s.add({"scene.waveform.period", "steps", "period of the pulsation", &w.period, 1e-9, kInf});
  s.add({"scene.waveform.rise_fraction", "",
         "fraction of the period spent expanding; < 0.5 = fast expansion, slow contraction",
         &w.rise_fraction, 1e-6, 1 - 1e-6});
  s.add({"scene.waveform.amplitude", "", "e - c swings between -amplitude and +amplitude",
         &w.amplitude, 0, 1});
  s.add({"scene.waveform.shape", "", "ramp: piecewise linear; sine: same timing, smooth",
         enum_binding(w.shape, {"ramp", "sine"})});
  s.add({"scene.waveform.phase", "periods", "phase per cell (cycled); empty: all in phase",
         &w.phase, -kInf, kInf});
}

void add_ga(ConfigSchema& s, GaParams& g) {
  s.section("ga", "the generational GA (docs/model.md section 13)");
  s.add({"ga.population", "individuals", "individuals per generation [paper: 100]", &g.population,
         2, 1000000});
  s.add({"ga.tournament", "individuals", "tournament size [paper: 5]", &g.tournament, 1, 1000});
  s.add({"ga.elitism", "individuals", "best individuals copied unchanged [paper: 5]", &g.elitism, 0,
         1000000});
  s.add({"ga.crossover_share", "", "fraction of offspring made by crossover [paper: 0.2]",
         &g.crossover_share, 0, 1});
  s.add({"ga.max_generations", "generations", "stop here at the latest", &g.max_generations, 1,
         100000000});
  s.add({"ga.plateau_generations", "generations",
         "stop when the best fitness has not risen for this many [paper: 500]",
         &g.plateau_generations, 1, 100000000});
  s.add({"ga.seed_trials", "genomes", "random genomes tried to find the viable seed genome",
         &g.seed_trials, 1, 100000000});
  s.add({"ga.offspring_attempts", "", "tries to replace a non-viable offspring",
         &g.offspring_attempts, 1, 100000});
  s.add({"ga.placements", "",
         "food placements: generation (the same for all of a generation, elites re-evaluated, "
         "champion the best of the latest generation) or individual (each its own, elites keep "
         "their fitness, champion the best ever recorded)",
         enum_binding(g.placements, {"individual", "generation"})});
  MutationParams& m = g.mutation;
  s.add({"ga.mutation.p_duplication", "", "per offspring: duplicate a segment", &m.p_duplication, 0,
         1});
  s.add({"ga.mutation.p_deletion", "", "per offspring: delete a segment", &m.p_deletion, 0, 1});
  s.add({"ga.mutation.segment_max", "elements", "longest duplicated or deleted segment",
         &m.segment_max, 1, 1000});
  s.add({"ga.mutation.p_type", "", "per element: P, T, D change type", &m.p_type, 0, 1});
  s.add({"ga.mutation.p_sign", "", "per element: the sign flips", &m.p_sign, 0, 1});
  s.add({"ga.mutation.p_coord", "", "per element: coordinates take a Gaussian step", &m.p_coord, 0,
         1});
  s.add({"ga.mutation.coord_sigma", "coordinate units", "standard deviation of that step",
         &m.coord_sigma, 0, 1e6});
  s.add({"ga.mutation.crossover_points", "", "cut points of multipoint crossover",
         &m.crossover_points, 1, 1000});
  // 8000 elements of at most 105 bytes a line keep a genome file below kMaxGenomeBytes.
  s.add({"ga.mutation.max_elements", "elements", "genomes never grow beyond this",
         &m.limits.max_elements, 1, 8000});
  RandomGenomeParams& r = g.random_genome;
  s.add({"ga.random_genome.units", "", "regulatory units of a random genome", &r.units, 1, 1000});
  s.add({"ga.random_genome.p_diffusive", "", "probability that a gene is D rather than T",
         &r.p_diffusive, 0, 1});
}

}  // namespace

std::filesystem::path Experiment::resolve(const std::string& file) const {
  const std::filesystem::path p(file);
  return p.is_absolute() ? p : base_dir / p;
}

std::string Experiment::location(const std::string& key) const {
  const auto it = where.find(key);
  return it != where.end() ? it->second : source;
}

ConfigSchema experiment_schema(Experiment& e) {
  ConfigSchema s;
  s.add({"name", "", "name of the experiment, used in reports", &e.name});
  s.add({"backend", "", "physics backend (animat backends lists them)", &e.backend});
  s.add(
      {"task", "", "task plugin: chemotaxis (test 1 + 4 food tests, Eq. 1), locomotion", &e.task});
  s.add({"plugin_dirs", "", "more plugin directories (relative to this file)", &e.plugin_dirs});
  s.add({"seed", "", "the run's seed; every random number derives from it", &e.seed, 0, kMaxSeed});
  add_scene(s, e.scene);
  add_model(s, e.model);
  add_ga(s, e.ga);
  s.section("skips", "work skipped when a scene does not need it (switch off to measure)");
  s.add({"skips.prune_grn", "", "leave out GRN products that cannot reach an output",
         &e.skips.prune_grn});
  s.add({"skips.stop_at_food", "", "end a food test when the particle is reached",
         &e.skips.stop_at_food});
  s.add({"skips.viability_early_out", "", "stop evaluating at the first failed viability check",
         &e.skips.viability_early_out});
  s.add({"skips.actuation_precheck", "",
         "decide viability (iii) from the controller alone before test 1 (its inputs do not depend "
         "on the physics), so a body that never actuates is not simulated",
         &e.skips.actuation_precheck});
  s.add({"skips.reuse_topology", "",
         "in development, rebuild outline and backend scene only when the Gabriel graph changes",
         &e.model.development.reuse_topology});
  s.add({"skips.chambers_only_in_adult", "",
         "in development, walk only the outer face (outline), not the future chambers",
         &e.model.development.chambers_only_in_adult});
  s.add({"skips.silent_inputs", "",
         "leave inputs that are 0 in this phase (morphogens in the adult, food without a particle) "
         "out of the GRN's sums",
         &e.model.inputs.skip_silent});
  s.add({"skips.diffusive_products_only", "",
         "diffuse only the diffusive products, none at all without any (off: every product, the "
         "others at rate 0)",
         &e.model.diffusion.diffusive_products_only});
  s.add({"skips.box2d_point_masses", "",
         "Box2D cells are bodies without fixtures (off: circle fixtures that collide with nothing)",
         &e.model.physics.box2d.point_masses});
  s.section("output", "the run directory");
  s.add({"output.checkpoint_every", "generations",
         "generations between checkpoints (written atomically, the last two kept)",
         &e.output.checkpoint_every, 1, 1000000});
  s.section("crossval", "animat crossval: the backends compared on this scene");
  s.add({"crossval.horizons", "steps", "steps after the start at which the backends are compared",
         &e.crossval.horizons, 1, 1e7});
  s.add({"crossval.backends", "", "backends compared; the first is the reference",
         &e.crossval.backends});
  s.add({"crossval.perturbation", "u",
         "also run the reference from cells moved this much: the scene's sensitivity (0: off)",
         &e.crossval.perturbation, 0, 1e3});
  s.add({"crossval.genomes_seed", "", "seed of the random genomes of --genomes N",
         &e.crossval.genomes_seed, 0, 2e9});
  return s;
}

Experiment parse_experiment(std::string_view text, std::string_view source,
                            const std::filesystem::path& base_dir) {
  check_yaml_limits(text, source, kMaxExperimentBytes, kMaxExperimentDepth);
  const YamlReader rd(source);
  const YAML::Node root = rd.load(text);
  if (!root.IsMap()) rd.fail(root.Mark(), "file", "expected a mapping of sections");
  rd.check_header(root, "animat-experiment", kExperimentFormatVersion);
  Experiment e;
  e.base_dir = base_dir;
  e.source = source;
  experiment_schema(e).read(root, rd, {"format", "version"}, &e.where);
  check_experiment(e);
  return e;
}

Experiment read_experiment_file(const std::filesystem::path& path) {
  return parse_experiment(read_file(path, kMaxExperimentBytes), path.string(), path.parent_path());
}

void apply_overrides(Experiment& e, const std::vector<std::string>& assignments) {
  const ConfigSchema schema = experiment_schema(e);
  for (const std::string& a : assignments) {
    schema.assign(a, "--set");
    e.where[a.substr(0, a.find('='))] = "--set";
  }
  check_experiment(e);
}

void check_experiment(const Experiment& e) {
  const auto given = [&](const std::string& key) {
    const auto it = e.where.find(key);
    return it != e.where.end() ? it->second : std::string();
  };
  // Points at an override among the keys (what broke a valid file), else at the first key given
  // in the file, else at the deepest section of the first key present, else at the file.
  const auto fail = [&](std::initializer_list<std::string> keys, const std::string& what) {
    std::string key = *keys.begin(), at;
    for (const std::string& k : keys)
      if (given(k).rfind("--", 0) == 0) {
        key = k, at = given(k);
        break;
      }
    for (auto k = keys.begin(); at.empty() && k != keys.end(); ++k)
      if (!given(*k).empty()) key = *k, at = given(*k);
    for (std::string s = key; at.empty();) {
      const std::size_t dot = s.rfind('.');
      if (dot == std::string::npos) break;
      s.resize(dot);
      at = given(s);
    }
    if (at.empty()) at = e.source + ":1:1";
    throw InputError(fmt::format("{}: {}: {}", at, key, what));
  };
  const GaParams& ga = e.ga;
  const TestsParams& t = e.model.tests;
  if (e.scene.start == SceneStart::kZygote && e.scene.controller == "waveform")
    fail({"scene.controller", "scene.start"},
         "a zygote needs the GRN controller (waveforms never divide)");
  if (e.scene.start == SceneStart::kBody && e.scene.body.empty() && e.scene.rows.empty())
    fail({"scene.rows", "scene.body", "scene.start"},
         "empty (an adult body needs scene.body or scene.rows)");
  if (e.crossval.backends.size() < 2) fail({"crossval.backends"}, "needs at least two backends");
  if (ga.elitism >= ga.population)
    fail({"ga.elitism", "ga.population"},
         fmt::format("ga.elitism ({}) must be smaller than ga.population ({})", ga.elitism,
                     ga.population));
  if (ga.tournament > ga.population)
    fail({"ga.tournament", "ga.population"},
         fmt::format("ga.tournament ({}) must not exceed ga.population ({})", ga.tournament,
                     ga.population));
  if (t.food_angle_min_deg > t.food_angle_max_deg)
    fail({"tests.food_angle_min_deg", "tests.food_angle_max_deg"},
         fmt::format("tests.food_angle_min_deg ({}) is above tests.food_angle_max_deg ({})",
                     t.food_angle_min_deg, t.food_angle_max_deg));
  if (t.food_distance_min > t.food_distance_max)
    fail({"tests.food_distance_min", "tests.food_distance_max"},
         fmt::format("tests.food_distance_min ({}) is above tests.food_distance_max ({})",
                     t.food_distance_min, t.food_distance_max));
  if (t.settle_steps > e.model.development.steps)
    fail({"tests.settle_steps", "development.steps"},
         fmt::format("tests.settle_steps ({}) is longer than development.steps ({})",
                     t.settle_steps, e.model.development.steps));
}

Experiment with_absolute_paths(const Experiment& e) {
  Experiment out = e;
  const auto absolute = [&](std::string& file) {
    std::error_code ec;
    if (file.empty()) return;
    const std::filesystem::path p = std::filesystem::absolute(e.resolve(file), ec);
    if (!ec) file = p.lexically_normal().string();
  };
  for (std::string& d : out.plugin_dirs) absolute(d);
  absolute(out.scene.body);
  absolute(out.scene.genome);
  return out;
}

std::string experiment_to_yaml(const Experiment& e) {
  Experiment copy = e;
  return fmt::format(
      "# animat experiment: every key, its [unit], meaning and (type)\n"
      "format: animat-experiment\nversion: {}\n{}",
      kExperimentFormatVersion, experiment_schema(copy).to_yaml());
}

std::string experiment_values_yaml(const Experiment& e) {
  Experiment copy = e;
  return fmt::format("format: animat-experiment\nversion: {}\n{}", kExperimentFormatVersion,
                     experiment_schema(copy).to_yaml(false));
}

}  // namespace animat
