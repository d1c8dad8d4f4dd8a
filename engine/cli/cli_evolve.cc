#include "engine/cli/cli_evolve.h"

#include <omp.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <exception>
#include <memory>
#include <optional>

#include <fmt/format.h>

#include "base/atomic_file.h"
#include "base/input_error.h"
#include "base/number_text.h"
#include "base/progress.h"
#include "engine/cli/cli_champion.h"
#include "engine/cli/cli_mpi.h"
#include "engine/cli/cli_numbers.h"
#include "engine/cli/cli_plugins.h"
#include "engine/config/embedded_experiments.h"
#include "engine/evaluation/assay.h"
#include "engine/evaluation/command_options.h"
#include "engine/evolution/evolution_run.h"
#include "genome/genome_file.h"

namespace animat {
namespace {

struct EvolveOptions {
  std::string file;
  std::string out;
  std::string resume;
  int threads = 0;
  int batch_lanes = PhysicsParams{}.batch_lanes;
  std::optional<int> seed;
  std::optional<int> generations;
  bool force = false;
  std::optional<int> runs;
  std::optional<int> run_index;
  std::vector<std::string> set;
  std::string program;  // the program's name as typed (argv[0]), for the hints printed
};

// One line rewritten in place on a terminal; one line per generation otherwise.
std::function<void(const GenerationStats&, const EvolutionState&)> progress(int max_generations) {
  struct Counters {
    std::chrono::steady_clock::time_point begin = std::chrono::steady_clock::now();
    long long evaluations = 0;
    int generations = 0;
  };
  auto c = std::make_shared<Counters>();
  const bool tty = isatty(fileno(stdout));
  return [=](const GenerationStats& g, const EvolutionState& s) {
    c->evaluations += g.evaluations;
    ++c->generations;
    const double t =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - c->begin).count();
    const double rate = t > 0 ? c->evaluations / t : 0.0;
    const int left = std::max(0, max_generations - g.generation);
    const std::string eta = s.finished ? "done" : clock_text(left * t / c->generations);
    const std::string line = fmt::format(
        "generation {} best {} mean {} evaluations/s {:.1f} ETA {}", g.generation,
        display_number(s.champion.eval.fitness, 4), display_number(g.mean, 4), rate, eta);
    if (tty) {
      fmt::print("\r{:<78}", line);
      if (s.finished) fmt::print("\n");
    } else {
      fmt::print("{}\n", line);
    }
    std::fflush(stdout);
  };
}

// The seed search comes before generation 0's line and may take a minute: its progress goes to
// standard error as its chunks of random genomes are done. The tasks run where they would
// without it, so nothing of the run changes.
class SeedSearchProgress final : public TaskDealer {
 public:
  SeedSearchProgress(const TaskDealer* inner, int seed_trials)
      : inner_(inner ? inner : &threads_), seed_trials_(seed_trials) {}
  std::vector<TaskResult> run(const Evolution& evolution, const TaskBatch& batch) const override {
    if (batch.kind != TaskKind::kSeedTrial) {
      search_.reset();  // found: its line ends
      return inner_->run(evolution, batch);
    }
    if (!search_)
      search_.emplace(
          "seed search", 0,
          fmt::format("random genomes tried for a viable seed (at most {})", seed_trials_));
    std::vector<TaskResult> out = inner_->run(evolution, batch);
    search_->add(batch.count);
    return out;
  }

 private:
  ThreadDealer threads_;
  const TaskDealer* inner_;
  int seed_trials_;
  mutable std::optional<Progress> search_;
};

// The run's outcome, the champion's assay verdict, and the commands that show it, with the
// program named as it was typed.
void report(const EvolutionState& s, const std::string& dir, const Experiment& e,
            const std::string& program) {
  const std::filesystem::path d = dir;
  const std::string champion = (d / "champion.yaml").string();
  fmt::print("{}: {} at generation {}; champion fitness {:.6g} (generation {}) in {}\n", dir,
             s.stop_reason, s.generation, s.champion.eval.fitness, s.champion_generation, champion);
  // The best so far, on placements common to every genome the hall of fame scored.
  const std::filesystem::path best = d / "best.yaml";
  GenomeOrigin origin;
  std::error_code ec;
  if (std::filesystem::is_regular_file(best, ec)) {
    parse_genome(read_file(best, kMaxGenomeBytes), best.string(), &origin);
    std::string fitness, generation;
    for (const auto& [k, v] : origin) {
      if (k == "fitness") fitness = v;
      if (k == "generation") generation = v;
    }
    fmt::print("best so far on the held-out placements: fitness {:.6g} (generation {}) in {}\n",
               std::stod(fitness), generation, best.string());
  }
  const Assay a = run_assay(s.champion.genome, e, champion_components(e), s.champion.eval_seed, {});
  fmt::print("champion {}\n", assay_verdict_line(a));
  fmt::print("see it: {} assay {}; {} replay {} --html {}; {} plot {} --svg {}\n", program,
             champion, program, champion, (d / "replay.html").string(), program, dir,
             (d / "fitness.svg").string());
}

// SIGINT and SIGTERM: once the run writes its directory, it ends after the current generation
// with a checkpoint of it (Interrupted); before, nothing is lost by ending at once. A second
// signal ends the process at once (SA_RESETHAND); every file is replaced atomically anyway.
// Under mpirun rank 0 never ends at once, so that it can end the other ranks: the generation
// under way is given up (a signalled mpirun sends its ranks SIGKILL a second after SIGTERM) and
// the run ends with a checkpoint of the one before, or without one before it writes.
StopRequest stop_request;
std::atomic<bool> with_workers{false};  // rank 0 of a run whose tasks go to other ranks

extern "C" void on_stop_signal(int sig) {
  stop_request.signal = sig;
  if (with_workers) {
    constexpr char msg[] =
        "animat: stopping: the generation under way is given up, the one before is saved "
        "(again: stop at once)\n";
    (void)!::write(STDERR_FILENO, msg, sizeof msg - 1);
    return;
  }
  if (!stop_request.writing) {
    constexpr char msg[] = "animat: interrupted before the run began writing; nothing was saved\n";
    (void)!::write(STDERR_FILENO, msg, sizeof msg - 1);
    ::_exit(128 + sig);
  }
  constexpr char msg[] =
      "animat: stopping after this generation, with a checkpoint (again: stop at once)\n";
  (void)!::write(STDERR_FILENO, msg, sizeof msg - 1);
}

// A rank that serves rank 0 only notes the first signal, however many come (mpirun sends SIGTERM
// to its ranks again when rank 0 exits first): it answers its tasks with it, and rank 0 ends the
// run for every rank.
extern "C" void on_worker_signal(int sig) {
  int none = 0;
  stop_request.signal.compare_exchange_strong(none, sig);
}

// Without SA_RESTART: a signalled mpirun no longer reads its ranks' stdout, and a write blocked
// on it must end for the stop to go on.
void handle_stop_signals(void (*handler)(int), int flags) {
  struct sigaction sa {};
  sa.sa_handler = handler;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = flags;
  ::sigaction(SIGINT, &sa, nullptr);
  ::sigaction(SIGTERM, &sa, nullptr);
}

void note(const std::string& n) {
  fmt::print(stderr, "animat: note: {}\n", n);
}

// ranks: the processes that serve this run (1 for each run of --runs).
RunOptions run_options(const std::string& dir, bool force, int max_generations, const Experiment& e,
                       int ranks) {
  RunOptions ro;
  ro.context = {omp_get_max_threads(), ranks, e.model.physics.batch_lanes};
  ro.dir = dir;
  ro.force = force;
  ro.on_generation = progress(max_generations);
  ro.stop = &stop_request;
  ro.on_note = note;
  return ro;
}

// Under mpirun: the other ranks get the experiment and serve the run's tasks until it ends (also
// when it ends by an exception), then exit with rank 0's code: 128 + the signal of a stop.
class Workers {
 public:
  explicit Workers(const Experiment& e) {
    if (mpi::size() < 2) return;
    with_workers = true;
    mpi::share_experiment(e);
    dealer_ = mpi::make_dealer(stop_request.signal);
  }
  ~Workers() {
    if (!dealer_) return;
    const int sig = stop_request.signal;
    const bool stopped = std::uncaught_exceptions() > 0 && sig;
    mpi::end_run(stopped ? 128 + sig : std::uncaught_exceptions() ? 2 : 0);
    with_workers = false;
    // Saved and every rank told: only exiting is left, and mpirun sends SIGTERM again to the
    // ranks still there when one exits first, which must not change this one's exit code.
    if (stopped) {
      ::signal(SIGINT, SIG_IGN);
      ::signal(SIGTERM, SIG_IGN);
    }
  }
  const TaskDealer* dealer() const { return dealer_.get(); }

 private:
  std::unique_ptr<TaskDealer> dealer_;
};

void resume(const EvolveOptions& o) {
  const std::filesystem::path dir = o.resume;
  Experiment e = read_run_experiment(dir);
  e.model.physics.batch_lanes = o.batch_lanes;
  check_plugin_names(e);
  const PluginRegistry& components = plugins_for(e);
  auto ran = std::make_shared<bool>(false);
  RunOptions ro =
      run_options(dir, false, o.generations.value_or(e.ga.max_generations), e, mpi::size());
  ro.on_generation = [ran, show = ro.on_generation](const GenerationStats& g,
                                                    const EvolutionState& s) {
    *ran = true;
    show(g, s);
  };
  ro.generations = o.generations;
  const EvolutionState s = [&] {
    const Workers workers(e);
    const SeedSearchProgress dealer(workers.dealer(), e.ga.seed_trials);
    ro.dealer = &dealer;
    return resume_evolution(e, ro, components);
  }();
  if (!*ran) fmt::print("{}: run already finished, nothing to do\n", o.resume);
  report(s, o.resume, e, o.program);
}

void run(const EvolveOptions& o) {
  if (o.threads > 0) omp_set_num_threads(o.threads);
  // Under mpirun, one run's ranks serve its rank 0; --runs deals whole runs over the ranks.
  if (mpi::rank() > 0 && !o.runs) {
    handle_stop_signals(on_worker_signal, 0);
    return mpi::serve([](const Experiment& e) -> const Components& { return plugins_for(e); },
                      stop_request.signal);
  }
  handle_stop_signals(on_stop_signal, SA_RESETHAND);
  if (!o.resume.empty()) return resume(o);
  Experiment e = o.file.empty() ? parse_experiment(kQuickExperiment, "<embedded quick.yaml>", ".")
                                : read_experiment_file(o.file);
  apply_overrides(e, o.set);
  e.model.physics.batch_lanes = o.batch_lanes;
  if (o.seed) e.seed = *o.seed, e.where["seed"] = "--seed";
  if (o.generations)
    e.ga.max_generations = *o.generations, e.where["ga.max_generations"] = "--generations";
  // Every check, whatever set the keys, and an unknown backend, controller or task stop here,
  // before any output.
  check_experiment(e);
  check_plugin_names(e);
  const PluginRegistry& components = plugins_for(e);
  const std::string base = o.out.empty() ? fmt::format("runs/{}-seed{}", e.name, e.seed) : o.out;
  std::vector<int> indices;
  if (o.runs) {  // under mpirun, rank r takes runs r, r + size, ...
    for (int i = mpi::rank(); i < *o.runs; i += mpi::size()) indices.push_back(i);
    if (indices.empty()) return;
  } else if (o.run_index) {
    indices.push_back(*o.run_index);
  }
  if (indices.empty()) {
    RunOptions ro = run_options(base, o.force, e.ga.max_generations, e, mpi::size());
    const EvolutionState s = [&] {
      const Workers workers(e);
      const SeedSearchProgress dealer(workers.dealer(), e.ga.seed_trials);
      ro.dealer = &dealer;
      return run_evolution(e, ro, components);
    }();
    report(s, base, e, o.program);
    return;
  }
  if (o.run_index && mpi::size() > 1)
    throw InputError(
        "--run-index names one run of one process: start it as a job array, not "
        "under mpirun");
  const auto run_dir = [&](int i) { return fmt::format("{}/run_{:03d}", base, i); };
  for (const int i : indices) check_new_run_dir(run_dir(i), o.force);  // before any run begins
  for (std::size_t k = 0; k < indices.size(); ++k) {
    const int i = indices[k];
    if (k > 0 && stop_request.signal)
      throw Interrupted(
          stop_request.signal, {},
          fmt::format("interrupted after {} finished; {} was not begun (start it with "
                      "--run-index {})",
                      run_dir(indices[k - 1]), run_dir(i), i));
    // Run i's seed derives from the base seed and the index (a SLURM array task's index).
    Experiment ei = e;
    ei.seed = run_index_seed(e.seed, i);
    const std::string dir = run_dir(i);
    const SeedSearchProgress dealer(nullptr, ei.ga.seed_trials);
    RunOptions ro = run_options(dir, o.force, ei.ga.max_generations, ei, 1);
    ro.dealer = &dealer;
    report(run_evolution(ei, ro, components), dir, ei, o.program);
  }
}

}  // namespace

void add_evolve_command(CLI::App& app, std::string program) {
  auto o = std::make_shared<EvolveOptions>();
  o->program = std::move(program);
  CLI::App* cmd =
      app.add_subcommand("evolve", "Evolve genomes (no FILE: the embedded experiments/quick.yaml)");
  cmd->add_option("file", o->file, "experiment file")->check(CLI::ExistingFile);
  cmd->add_option("--out", o->out, "run directory (default runs/NAME-seedS)");
  cmd->add_option(flag_name(options::kThreads), o->threads, "worker threads (default: all cores)")
      ->transform(option_check(options::kThreads));
  cmd->add_option("--batch-lanes", o->batch_lanes,
                  "an individual's food tests stepped side by side as lanes of one batch "
                  "(native backend; the same results at every value)")
      ->check(CLI::Range(1, 64));
  cmd->add_option("--seed", o->seed, "the run's seed (overrides the experiment's)")
      ->check(CLI::Range(0, kMaxSeed));
  cmd->add_option("--generations", o->generations,
                  "stop after G generations at the latest (with --resume: sets the run's "
                  "ga.max_generations, e.g. to run a finished run further)")
      ->check(CLI::Range(1, 100000000));
  auto* resume = cmd->add_option("--resume", o->resume, "continue the run in DIR")
                     ->check(CLI::ExistingDirectory);
  cmd->add_flag("--force", o->force,
                "replace an existing run directory (only one; once the new run begins)");
  auto* runs = cmd->add_option("--runs", o->runs, "N independent runs, DIR/run_000 ...")
                   ->check(CLI::Range(1, 100000));
  auto* index = cmd->add_option("--run-index", o->run_index,
                                "only run I of --runs (seed derived from I; for job arrays)")
                    ->check(CLI::Range(0, 100000));
  cmd->add_option("--set", o->set, "override a key, e.g. --set ga.population=50 (repeatable)");
  runs->excludes(index);
  resume->excludes(runs)->excludes(index);
  add_allow_plugin_dirs_flag(*cmd);
  cmd->callback([o] {
    if (!o->resume.empty() &&
        (!o->file.empty() || !o->out.empty() || o->seed || !o->set.empty() || o->force))
      throw CLI::ValidationError("--resume",
                                 "continues a run as it was set up; only --generations, --threads, "
                                 "--batch-lanes and --allow-plugin-dirs go with it");
    run(*o);
  });
}

}  // namespace animat
