// An experiment as read from YAML (`format: animat-experiment`): the model's constants, the
// scene (how the body starts and what drives it), the backend and each command's settings.
// Every key is listed with its unit and meaning by `animat config --defaults`.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "engine/body/controller_waveform.h"
#include "engine/config/config_schema.h"
#include "engine/model/model_params.h"
#include "genome/genome_operators.h"
#include "genome/genome_random.h"

namespace animat {

inline constexpr int kExperimentFormatVersion = 1;
inline constexpr std::size_t kMaxExperimentBytes = 1 << 20;
inline constexpr int kMaxExperimentDepth = 32;
// The largest `seed`: 31 bits, the range of the seeds --run-index derives.
inline constexpr int kMaxSeed = 0x7fffffff;

enum class SceneStart : std::uint8_t {
  kZygote,  // one cell, developing under the controller, then matured
  kBody,    // an adult body given by cell positions (scene.body or scene.rows), matured at once
};

// Each struct's describe() is the one description of its keys (unit, meaning, range), which the
// schema reads files through and `animat config --defaults` prints; a key's path is the
// field's path in Experiment (with "model." left out for the model's sections).
struct SceneParams {
  SceneStart start = SceneStart::kZygote;
  std::string body;
  std::vector<int> rows{3, 3, 3, 2, 2, 1};
  double row_spacing = 16.0;
  std::string controller = "grn";
  std::string genome;
  WaveformParams waveform;

  template <typename Keys>
  void describe(Keys& k) {
    k.choice("start", start, {"zygote", "body"},
             "zygote: develop from one cell; body: an adult body at once");
    k("body", body, "", "animat-body file (relative to this file); empty: use rows");
    k("rows", rows, "cells", "cells per row along +x, each row centred on the x axis", 1, 32);
    k("row_spacing", row_spacing, "u", "distance between neighbouring cells of the rows body",
      1e-9);
    k("controller", controller, "",
      "controller plugin: grn (the genome's GRN) or waveform (prescribed)");
    k("genome", genome, "", "animat-genome file (relative to this file)");
    k.section("waveform", waveform);
  }
};

// Where the food particles of an evaluation come from.
enum class FoodPlacements : std::uint8_t {
  // Each individual draws its own; elites keep the evaluation they were copied with, and the
  // champion is the best fitness ever recorded (the paper does not say more).
  kIndividual,
  // One set of draws per generation, the same for every individual of it (new ones each
  // generation); elites are re-evaluated on it, and the champion is the best of the latest
  // generation: fitness compares bodies, not luck.
  kGeneration,
};

// The generational GA of docs/model.md section 13.
struct GaParams {
  int population = 100;
  int tournament = 5;
  int elitism = 5;
  double crossover_share = 0.2;
  int max_generations = 3000;
  int plateau_generations = 500;
  int seed_trials = 5000;
  int offspring_attempts = 20;  // then the slot keeps a non-viable one (fitness 0)
  // Viability (iv) from this generation on: a body that grows a line is not viable (-1: never);
  // with chambers_from, one that grows no chamber (a line or a chain).
  int no_lines_from = -1;
  int chambers_from = -1;
  FoodPlacements placements = FoodPlacements::kGeneration;
  MutationParams mutation;
  RandomGenomeParams random_genome;

  template <typename Keys>
  void describe(Keys& k) {
    k("population", population, "individuals", "individuals per generation [paper: 100]", 2,
      1000000);
    k("tournament", tournament, "individuals", "tournament size [paper: 5]", 1, 1000);
    k("elitism", elitism, "individuals", "best individuals copied unchanged [paper: 5]", 0,
      1000000);
    k("crossover_share", crossover_share, "",
      "fraction of offspring made by crossover [paper: 0.2]", 0, 1);
    k("max_generations", max_generations, "generations", "stop here at the latest", 1, 100000000);
    k("plateau_generations", plateau_generations, "generations",
      "stop when the best fitness has not risen for this many [paper: 500]", 1, 100000000);
    k("seed_trials", seed_trials, "genomes", "random genomes tried to find the viable seed genome",
      1, 100000000);
    k("offspring_attempts", offspring_attempts, "", "tries to replace a non-viable offspring", 1,
      100000);
    k.added("no_lines_from", no_lines_from, -1, "generation",
            "viability (iv) from this generation on (0: also the seed search): a body that grows "
            "a line (no chamber, every cell on one axis) is not viable; -1: never",
            -1, 100000000);
    k.added("chambers_from", chambers_from, -1, "generation",
            "viability (iv) from this generation on (0: also the seed search): a body that grows "
            "no chamber (a line or a chain) is not viable; -1: never",
            -1, 100000000);
    k.choice("placements", placements, {"individual", "generation"},
             "food placements: generation (the same for all of a generation, elites "
             "re-evaluated, champion the best of the latest generation) or individual (each its "
             "own, elites keep their fitness, champion the best ever recorded)");
    k.section("mutation", mutation);
    k.section("random_genome", random_genome);
  }
};

struct OutputParams {
  int checkpoint_every = 10;

  template <typename Keys>
  void describe(Keys& k) {
    k("checkpoint_every", checkpoint_every, "generations",
      "generations between checkpoints (written atomically, the last two kept)", 1, 1000000);
  }
};

struct CrossvalParams {
  std::vector<int> horizons{1, 10, 100, 1000};
  std::vector<std::string> backends{"native", "box2d"};
  double perturbation = 1e-6;
  int genomes_seed = 1;

  template <typename Keys>
  void describe(Keys& k) {
    k("horizons", horizons, "steps", "steps after the start at which the backends are compared", 1,
      1e7);
    k("backends", backends, "", "backends compared; the first is the reference");
    k("perturbation", perturbation, "u",
      "also run the reference from cells moved this much: the scene's sensitivity (0: off)", 0,
      1e3);
    k("genomes_seed", genomes_seed, "", "seed of the random genomes of --genomes N", 0, 2e9);
  }
};

struct Experiment {
  std::string name = "experiment";
  std::string backend = "native";
  std::string task = "chemotaxis";
  std::vector<std::string> plugin_dirs;  // searched after the default plugin directories
  int seed = 1;
  GaParams ga;
  OutputParams output;
  ModelParams model;
  SceneParams scene;
  CrossvalParams crossval;
  std::filesystem::path base_dir;     // where relative file names resolve (the file's folder)
  std::string source = "<defaults>";  // the file it was read from, for error messages
  // "FILE:LINE:COL" of each key (and section) given in the file, or the command-line option
  // that set it ("--set", "--seed", "--generations").
  std::map<std::string, std::string> where;

  // Where a key was given ("FILE:LINE:COL"), or the file's name when it was not.
  std::string location(const std::string& key) const;

  std::filesystem::path resolve(const std::string& file) const;

  // Every key of an experiment file, in the order `animat config --defaults` prints them.
  template <typename Keys>
  void describe(Keys& k) {
    k("name", name, "", "name of the experiment, used in reports");
    k("backend", backend, "", "physics backend (animat backends lists them)");
    k("task", task, "", "task plugin: chemotaxis (test 1 + 4 food tests, Eq. 1), locomotion");
    k("plugin_dirs", plugin_dirs, "", "more plugin directories (relative to this file)");
    k("seed", seed, "", "the run's seed; every random number derives from it", 0, kMaxSeed);
    k.section("scene", scene, "how the body starts and what drives it");
    model.describe(k);
    k.section("ga", ga, "the generational GA (docs/model.md section 13)");
    k.section("skips", model.skips,
              "work skipped when a scene does not need it (switch off to measure)");
    k.section("output", output, "the run directory");
    k.section("crossval", crossval, "animat crossval: the backends compared on this scene");
  }
};

// The table binding every key of `e` (read and printed through it).
ConfigSchema experiment_schema(Experiment& e);

// Throws InputError "SOURCE:LINE:COL: key.path: problem" on any invalid content.
Experiment parse_experiment(std::string_view text, std::string_view source,
                            const std::filesystem::path& base_dir);
Experiment read_experiment_file(const std::filesystem::path& path);
// Applies `key.path=value` overrides in order (each key's `where` becomes `option`, the
// command-line option that gave them), then check_experiment.
void apply_overrides(Experiment& e, const std::vector<std::string>& assignments,
                     const std::string& option = "--set");
// The checks between keys (ga.elitism below ga.population, ...), whatever set them: a file, an
// override or a command-line option. Throws InputError "WHERE: key: problem", WHERE being the
// key's "FILE:LINE:COL" or the option that set it (e.where).
void check_experiment(const Experiment& e);

// The experiment with its file names (plugin_dirs, scene.body, scene.genome) made absolute,
// as a run directory keeps it: the same files wherever it is read from.
Experiment with_absolute_paths(const Experiment& e);

// The complete experiment as YAML, every key commented with its unit and meaning.
std::string experiment_to_yaml(const Experiment& e);
// Its values alone, without a comment: what an experiment's hash is taken over, so that a
// reworded description never makes a run another experiment.
std::string experiment_values_yaml(const Experiment& e);

}  // namespace animat
