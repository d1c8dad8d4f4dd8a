// An evolution run in its run directory:
//   .animat-run       the marker that makes it a run directory, its lock and its record of the
//                     files it made (run_directory.h)
//   experiment.yaml   the resolved experiment, file names absolute (what --resume reads back)
//   generations.csv   one row per generation
//   champion.yaml     the best genome so far, with the experiment's hash
//   evolve.log        the run's log (spdlog), appended to by every resume
//   evolve.jsonl      the same events as JSON Lines, one object a line (run_jsonl.h)
//   champions.yaml    each generation's best individual, a line a generation
//   hall_of_fame.yaml the 10 best viable genomes of the run (engine/evolution/hall_of_fame.h)
//   provenance.yaml   what ran it: version, commit, build, host, threads, ranks, command line,
//                     start and end time, exit status; one entry per start and resume
//                     (base/provenance.h)
//   checkpoint_NNNNNN.yaml   every output.checkpoint_every generations, the last two (by
//                            generation) kept
// Every file is written atomically. A run killed at any moment resumes from its newest
// readable checkpoint and reproduces the uninterrupted run exactly.
#pragma once

#include <atomic>
#include <filesystem>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>

#include "base/provenance.h"
#include "engine/evolution/evolution.h"

namespace animat {

// A request to stop, set by a signal handler: the run ends after its current generation,
// saves a checkpoint of it and throws Interrupted. A dealer that gives the generation up instead
// (BatchAbandoned) ends it at once, with a checkpoint of the generation before.
struct StopRequest {
  std::atomic<int> signal{0};
  // Set once the run begins to write its directory; until then a signal can end the process
  // at once (nothing would be lost).
  std::atomic<bool> writing{false};
};

struct RunOptions {
  std::filesystem::path dir;
  bool force = false;  // replace an existing run directory
  // Called after every generation (progress display); not called from worker threads.
  std::function<void(const GenerationStats&, const EvolutionState&)> on_generation;
  StopRequest* stop = nullptr;
  // resume_evolution only: set ga.max_generations to this, e.g. to run a finished run further.
  std::optional<int> generations;
  // Remarks that do not stop the command (a damaged checkpoint skipped, ...); also logged.
  std::function<void(const std::string&)> on_note;
  // Where the GA's tasks run (other processes, say); nullptr: this process's threads.
  const TaskDealer* dealer = nullptr;
  // Threads, ranks and batch width, for provenance.yaml.
  RunContext context;
};

// Thrown when a StopRequest or an abandoned batch ended a run: what was saved, for the message and
// exit code, and the run directory to resume (empty when there is none).
class Interrupted : public std::runtime_error {
 public:
  Interrupted(int signal, std::filesystem::path dir, const std::string& what)
      : std::runtime_error(what), signal_(signal), dir_(std::move(dir)) {}
  int signal() const { return signal_; }
  const std::filesystem::path& dir() const { return dir_; }

 private:
  int signal_;
  std::filesystem::path dir_;
};

// FNV-1a of the resolved experiment text, as 16 hex digits: what a checkpoint must match.
std::string experiment_hash(const Experiment& e);
// The same without the keys that only say when the GA stops (ga.max_generations,
// ga.plateau_generations, output.checkpoint_every) and with file names absolute: what an
// evolved genome's evaluation depends on (champion.yaml's origin.experiment_hash).
std::string evaluation_hash(const Experiment& e);

// The seed of run `index` of --runs / --run-index, derived from the base seed; always a valid
// `seed` (0 to kMaxSeed).
int run_index_seed(int base_seed, int index);

// Refuses (InputError) a directory a new run cannot go to: one that exists without force, or
// exists and is not a run directory (force replaces only those). Touches nothing.
void check_new_run_dir(const std::filesystem::path& dir, bool force);

// Starts a new run in o.dir and runs it to the end. Nothing is written or removed before the
// seed genome is found; with o.force an existing run directory is locked at once, and only its
// run files are replaced, then.
EvolutionState run_evolution(const Experiment& e, const RunOptions& o, const Components& make);

// The experiment of the run directory `dir` (its experiment.yaml); InputError when `dir` is not
// a run directory.
Experiment read_run_experiment(const std::filesystem::path& dir);

// Continues the run in o.dir, whose experiment (read_run_experiment) is `e`, from its newest
// checkpoint of that experiment; a finished run is returned as is. Never removes anything but
// the run's own stale temporary files: a run without a usable checkpoint is refused
// (InputError saying why), unless it has none at all (killed before its first one), when it
// starts again.
EvolutionState resume_evolution(const Experiment& e, const RunOptions& o, const Components& make);

std::string generations_csv_header();
std::string generations_csv_row(const GenerationStats& g);
// A generations.csv of an older version (without std_fitness, min_fitness, best_so_far) in
// today's columns: the missing ones empty, best_so_far computed from best_fitness.
std::string upgraded_generations_csv(const std::string& csv);

}  // namespace animat
