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

struct SceneParams {
  SceneStart start = SceneStart::kZygote;
  std::string body;                         // animat-body file, relative to the experiment file
  std::vector<int> rows{3, 3, 3, 2, 2, 1};  // cells per row along +x when body is empty
  double row_spacing = 16.0;                // u, between neighbouring cells of the rows body
  // Controller plugin: "grn" (the genome's GRN) or "waveform" (scene.waveform), or another.
  std::string controller = "grn";
  std::string genome;  // animat-genome file, relative to the experiment file
  WaveformParams waveform;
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
  int population = 100;           // individuals per generation [paper]
  int tournament = 5;             // tournament size [paper]
  int elitism = 5;                // best individuals copied unchanged [paper]
  double crossover_share = 0.2;   // fraction of offspring made by crossover [paper]
  int max_generations = 3000;     // stop here at the latest
  int plateau_generations = 500;  // stop when the best fitness has not risen for this many [paper]
  int seed_trials = 5000;         // random genomes tried to find the viable seed genome
  int offspring_attempts = 20;    // tries to replace a non-viable offspring before the slot
                                  // keeps a non-viable one (fitness 0)
  FoodPlacements placements = FoodPlacements::kGeneration;
  MutationParams mutation;
  RandomGenomeParams random_genome;
};

// Work skipped because a scene does not need it; each switch exists to measure what it saves
// (docs/benchmarks.md) and is shown there not to change results.
struct SkipParams {
  bool prune_grn = true;            // leave out GRN products that cannot reach an output
  bool stop_at_food = true;         // end a food test when the particle is reached
  bool viability_early_out = true;  // stop evaluating at the first failed viability check
  // With viability_early_out: decide viability (iii) from the controller alone before test 1,
  // so a body that never actuates is not simulated through it.
  bool actuation_precheck = true;
};

struct OutputParams {
  int checkpoint_every = 10;  // generations between checkpoints (the last two are kept)
};

struct CrossvalParams {
  // Steps after the start of the scene at which the backends are compared.
  std::vector<int> horizons{1, 10, 100, 1000};
  std::vector<std::string> backends{"native", "box2d"};  // the first is the reference
  // u: the reference is also run from cells moved by this much, to measure how sensitive the
  // scene itself is (0: off).
  double perturbation = 1e-6;
  int genomes_seed = 1;  // seed of the random genomes of `animat crossval --genomes N`
};

struct Experiment {
  std::string name = "experiment";
  std::string backend = "native";  // physics backend of the main job (`animat backends`)
  // Task plugin: "chemotaxis" (test 1 and four food tests, Eq. 1 [paper]), "locomotion"
  // (test 1 only, d / c_m), or another.
  std::string task = "chemotaxis";
  std::vector<std::string> plugin_dirs;  // searched after the default plugin directories
  int seed = 1;                          // the run's seed: every random number derives from it
  GaParams ga;
  SkipParams skips;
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
};

// The table binding every key of `e` (read and printed through it).
ConfigSchema experiment_schema(Experiment& e);

// Throws InputError "SOURCE:LINE:COL: key.path: problem" on any invalid content.
Experiment parse_experiment(std::string_view text, std::string_view source,
                            const std::filesystem::path& base_dir);
Experiment read_experiment_file(const std::filesystem::path& path);
// Applies `key.path=value` overrides (`--set`) in order (each key's `where` becomes "--set"),
// then check_experiment.
void apply_overrides(Experiment& e, const std::vector<std::string>& assignments);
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
