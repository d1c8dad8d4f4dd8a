#include "engine/evolution/evolution_run.h"

#include <spdlog/sinks/base_sink.h>
#include <spdlog/spdlog.h>

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <limits>
#include <memory>
#include <mutex>
#include <string_view>
#include <system_error>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "base/atomic_file.h"
#include "base/input_error.h"
#include "base/provenance.h"
#include "base/rng.h"
#include "base/yaml_reader.h"
#include "engine/evolution/evolution_checkpoint.h"
#include "engine/evolution/hall_of_fame.h"
#include "engine/evolution/run_directory.h"
#include "engine/evolution/run_jsonl.h"
#include "genome/genome_file.h"

namespace animat {
namespace {

namespace fs = std::filesystem;

fs::path checkpoint_path(const fs::path& dir, int generation) {
  return dir / fmt::format("checkpoint_{:06d}.yaml", generation);
}

std::string signal_name(int sig) {
  if (sig == SIGINT) return "SIGINT";
  if (sig == SIGTERM) return "SIGTERM";
  return fmt::format("signal {}", sig);
}

// Marks the time the run writes its directory: before it, a signal may end the process at once.
class Writing {
 public:
  explicit Writing(StopRequest* stop) : stop_(stop) {
    if (stop_) stop_->writing = true;
  }
  Writing(const Writing&) = delete;
  Writing& operator=(const Writing&) = delete;
  ~Writing() {
    if (stop_) stop_->writing = false;
  }

 private:
  StopRequest* stop_;
};

// spdlog's file sinks open by name, through links and into FIFOs: this one appends to a
// descriptor the run directory opened.
class DescriptorSink final : public spdlog::sinks::base_sink<std::mutex> {
 public:
  explicit DescriptorSink(int fd) : fd_(fd) {}
  ~DescriptorSink() override { ::close(fd_); }

 protected:
  void sink_it_(const spdlog::details::log_msg& msg) override {
    spdlog::memory_buf_t line;
    formatter_->format(msg, line);
    for (std::size_t done = 0; done < line.size();) {
      const ssize_t w = ::write(fd_, line.data() + done, line.size() - done);
      if (w < 0 && errno == EINTR) continue;
      if (w <= 0) return;  // the log is a record, not a result: a full disk must not end the run
      done += static_cast<std::size_t>(w);
    }
  }
  void flush_() override {}

 private:
  int fd_;
};

// The best_so_far of the last row of a generations.csv in today's columns.
double last_best_so_far(const std::string& csv) {
  const std::size_t end = csv.find_last_not_of('\n');
  if (end == std::string::npos) return -std::numeric_limits<double>::infinity();
  const std::size_t begin = csv.rfind('\n', end);
  if (begin == std::string::npos) return -std::numeric_limits<double>::infinity();  // header only
  std::string_view line = std::string_view(csv).substr(begin + 1, end - begin);
  for (int k = 0; k < 6; ++k) line.remove_prefix(std::min(line.find(',') + 1, line.size()));
  try {
    return std::stod(std::string(line.substr(0, line.find(','))));
  } catch (const std::exception&) {
    return -std::numeric_limits<double>::infinity();
  }
}

// Writes all of text to fd (an append: a short write continues); false on an error.
bool write_all(int fd, std::string_view text) {
  while (!text.empty()) {
    const ssize_t w = ::write(fd, text.data(), text.size());
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) return false;
    text.remove_prefix(static_cast<std::size_t>(w));
  }
  return true;
}

class Run {
 public:
  Run(const Experiment& e, const RunOptions& o, const Components& make)
      : e_(e),
        o_(o),
        evolution_(e, make),
        hash_(experiment_hash(e)),
        evaluation_hash_(evaluation_hash(e)),
        hall_(evolution_.held_out_seed()) {
    if (o.dealer) evolution_.set_dealer(*o.dealer);
  }
  Run(const Run&) = delete;
  Run& operator=(const Run&) = delete;
  ~Run() {
    if (jsonl_fd_ >= 0) ::close(jsonl_fd_);
  }

  // Where the run writes from now on.
  void attach(RunDirectory& dir) { dir_ = &dir; }

  // The seed-genome search and generation 0, in memory: nothing is written.
  GenerationStats begin(EvolutionState& s) {
    const auto t0 = std::chrono::steady_clock::now();
    const GenerationStats g = evolution_.start(s);
    search_seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return g;
  }

  EvolutionState fresh(EvolutionState s, const GenerationStats& g,
                       const std::vector<std::string>& notes) {
    open_log(notes);
    logger_->info("run '{}' seed {} backend {} population {}: seed genome search", e_.name, e_.seed,
                  e_.backend, e_.ga.population);
    logger_->info(
        "seed genome: random genome {} ({} elements, {} cells, fitness {:.6g}); generation 0 "
        "after {:.2f} s",
        s.seed_trial, s.population[0].genome.elements.size(), s.population[0].eval.cells,
        s.population[0].eval.fitness, search_seconds_);
    event(JsonLine("start")
              .add("run", e_.name)
              .add("seed", e_.seed)
              .add("backend", e_.backend)
              .add("population", e_.ga.population)
              .add("seed_trial", s.seed_trial)
              .add("seed_search_seconds", search_seconds_));
    record_session(0);
    dir_->write("champions.yaml", "");
    csv_ = generations_csv_header();
    after_generation(s, g);
    return loop(s);
  }

  EvolutionState resumed(Checkpoint c, const std::vector<std::string>& notes) {
    open_log(notes);
    csv_ = upgraded_generations_csv(c.generations_csv);
    best_so_far_ = last_best_so_far(csv_);
    EvolutionState s = std::move(c.state);
    last_checkpoint_ = s.generation;
    logger_->info("resumed at generation {} (best fitness {:.6g})", s.generation,
                  s.champion.eval.fitness);
    event(JsonLine("resume").add("generation", s.generation).add("best_so_far", best_so_far_));
    record_session(s.generation);
    // The generations after the checkpoint come again, the same.
    std::string champions;
    try {
      champions = dir_->read("champions.yaml");
    } catch (const InputError&) {
    }
    dir_->write("champions.yaml", champions_up_to(champions, s.generation));
    // A hall of an older version, scored on each generation's own placements, is scored again
    // on the held-out ones; a checkpoint without one begins it with the population's best.
    std::vector<FameEntry> kept, again;
    if (c.hall_of_fame)
      for (FameEntry& f : *c.hall_of_fame)
        (f.eval_seed == hall_.held_out_seed() ? kept : again).push_back(std::move(f));
    else
      again.push_back({s.generation, 0.0, 0, best_of(s).genome});
    hall_.set_entries(std::move(kept));
    for (const FameEntry& f : again) enter(f.genome, f.generation);
    best_written_ = hall_.entries().empty() ? Genome{} : hall_.entries()[0].genome;
    dir_->write("generations.csv", csv_);
    return loop(s);
  }

 private:
  // provenance.yaml gains an entry for this start or resume (a file the run did not write, or
  // cannot read, is started again).
  void record_session(int generation) {
    std::string text;
    try {
      text = dir_->read("provenance.yaml", kMaxProvenanceBytes);
    } catch (const InputError&) {
    }
    if (text.find("sessions:\n") != 0) text = "sessions:\n";
    text += fmt::format("  - from_generation: {}\n", generation);
    text += provenance_yaml(o_.context, 4);
    dir_->write("provenance.yaml", text);
    const std::string line = provenance_comment(o_.context);
    logger_->info("{}", line.substr(2, line.size() - 3));
    JsonLine session("session");
    session.add("from_generation", generation);
    for (const auto& [k, v] : provenance_fields(o_.context)) session.add(k, v);
    event(session);
  }

  // The session's entry of provenance.yaml gains its end: when, and the exit code it ends the
  // command with (0, 128 + a signal, 2 for an error). An error of its own is not reported
  // over the one that ended the run.
  void end_session(int exit_status) noexcept {
    try {
      dir_->write("provenance.yaml", dir_->read("provenance.yaml", kMaxProvenanceBytes) +
                                         fmt::format("    ended: {}\n    exit_status: {}\n",
                                                     yaml_double_quoted(utc_now()), exit_status));
    } catch (...) {
    }
  }

  // evolve.jsonl gains a line; like evolve.log, a record that a full disk must not end the run
  // for.
  void event(const JsonLine& j) { (void)write_all(jsonl_fd_, j.text()); }

  static const Individual& best_of(const EvolutionState& s) {
    return *std::max_element(
        s.population.begin(), s.population.end(),
        [](const Individual& a, const Individual& b) { return a.eval.fitness < b.eval.fitness; });
  }

  // A generation's best enters the hall of fame, scored on the held-out placements (once: a
  // genome's score there never changes).
  void enter(const Genome& genome, int generation) {
    if (!hall_.contains(genome))
      hall_.add(genome, generation, evolution_.evaluate_held_out(genome));
  }

  // What champion.yaml and best.yaml say of where a genome comes from, and the session that
  // wrote it (provenance.yaml has all).
  GenomeOrigin origin(int generation, double fitness, std::uint64_t eval_seed,
                      const GenomeOrigin& more) const {
    GenomeOrigin o{{"experiment_hash", evaluation_hash_},
                   {"generation", std::to_string(generation)},
                   {"fitness", fmt::format("{:.17g}", fitness)},
                   {"seed", std::to_string(e_.seed)},
                   {"evaluation_seed", std::to_string(eval_seed)}};
    o.insert(o.end(), more.begin(), more.end());
    o.emplace_back("program", "animat " + program_version());
    for (const auto& [k, v] : provenance_fields(o_.context))
      if (k == "build" || k == "lanes" || k == "host" || k == "threads" || k == "ranks" ||
          k == "batch_lanes" || k == "started")
        o.emplace_back(k, v);
    return o;
  }

  // champions.yaml gains the generation's best individual; the hall of fame takes it, and
  // hall_of_fame.yaml is rewritten (best.yaml too when its first changed).
  void record_fame(const EvolutionState& s) {
    const Individual& best = best_of(s);
    const std::string line =
        champion_line({s.generation, best.eval.fitness, best.eval_seed, best.genome});
    const int fd = dir_->open_append("champions.yaml");
    const bool written = write_all(fd, line);
    ::close(fd);
    if (!written)
      throw InputError(fmt::format("{}: cannot write: {}", (o_.dir / "champions.yaml").string(),
                                   std::strerror(errno)));
    enter(best.genome, s.generation);
    dir_->write("hall_of_fame.yaml", hall_.to_yaml());
    if (hall_.entries().empty() || hall_.entries()[0].genome == best_written_) return;
    const FameEntry& top = hall_.entries()[0];
    dir_->write("best.yaml",
                genome_to_yaml(top.genome, origin(top.generation, top.fitness, top.eval_seed,
                                                  {{"placements", "held-out"}})));
    best_written_ = top.genome;
  }

  void open_log(const std::vector<std::string>& notes) {
    logger_ = std::make_shared<spdlog::logger>(
        "evolve", std::make_shared<DescriptorSink>(dir_->open_append("evolve.log")));
    logger_->flush_on(spdlog::level::info);
    jsonl_fd_ = dir_->open_append("evolve.jsonl");
    for (const std::string& n : notes) {
      logger_->info("{}", n);
      event(JsonLine("note").add("text", n));
    }
  }

  EvolutionState loop(EvolutionState& s) {
    try {
      while (!s.finished) {
        if (o_.stop && o_.stop->signal) interrupt(s, o_.stop->signal);
        GenerationStats g;
        try {
          g = evolution_.next(s);
        } catch (const BatchAbandoned& a) {  // s is still the last finished generation
          interrupt(s, a.signal());
        }
        after_generation(s, g);
      }
    } catch (const Interrupted& i) {
      end_session(128 + i.signal());
      throw;
    } catch (...) {
      end_session(2);
      throw;
    }
    logger_->info("finished at generation {}: {}; best fitness {:.6g} (generation {})",
                  s.generation, s.stop_reason, s.champion.eval.fitness, s.champion_generation);
    event(JsonLine("finished")
              .add("generation", s.generation)
              .add("reason", s.stop_reason)
              .add("best_fitness", s.champion.eval.fitness)
              .add("champion_generation", s.champion_generation));
    end_session(0);
    return s;
  }

  [[noreturn]] void interrupt(const EvolutionState& s, int sig) {
    if (last_checkpoint_ != s.generation) write_checkpoint(s);
    const std::string what =
        fmt::format("{}: interrupted by {} after generation {}; saved {}", o_.dir.string(),
                    signal_name(sig), s.generation, checkpoint_path(o_.dir, s.generation).string());
    logger_->info("{}; continue with: animat evolve --resume {}", what, o_.dir.string());
    event(JsonLine("interrupted").add("generation", s.generation).add("signal", sig));
    throw Interrupted(sig, o_.dir, what);
  }

  void write_checkpoint(const EvolutionState& s) {
    dir_->write(checkpoint_path(o_.dir, s.generation).filename().string(),
                checkpoint_to_yaml({hash_, s, csv_, hall_.entries()}));
    last_checkpoint_ = s.generation;
    // Kept: this one and the newest of the run's own before it. Files the run did not write,
    // and its own of later generations (skipped as unusable by a resume), stay.
    const std::vector<fs::path> own = dir_->checkpoints(true);
    const auto generation = [](const fs::path& p) {
      return checkpoint_generation(p.filename().string());
    };
    long long previous = -1;
    for (const fs::path& p : own)
      if (generation(p) < s.generation) previous = std::max(previous, generation(p));
    for (const fs::path& p : own)
      if (generation(p) < previous) dir_->remove(p.filename().string());
  }

  void after_generation(EvolutionState& s, GenerationStats g) {
    best_so_far_ = std::max(best_so_far_, g.best);
    g.best_so_far = best_so_far_;
    csv_ += generations_csv_row(g);
    dir_->write("generations.csv", csv_);
    record_fame(s);
    // With shared placements the champion is measured again every generation.
    // Its fitness is of this generation's placements when they are shared, else of the
    // generation it was measured in (champion_generation).
    const bool shared = e_.ga.placements == FoodPlacements::kGeneration;
    if (s.champion_generation == s.generation || shared)
      dir_->write("champion.yaml",
                  genome_to_yaml(s.champion.genome,
                                 origin(shared ? s.generation : s.champion_generation,
                                        s.champion.eval.fitness, s.champion.eval_seed,
                                        {{"champion_since", std::to_string(s.champion_generation)},
                                         {"placements", shared ? "generation" : "individual"}})));
    if (s.finished || s.generation % e_.output.checkpoint_every == 0) write_checkpoint(s);
    logger_->info(
        "generation {} best {:.6g} mean {:.6g} median {:.6g} viable {:.2f} evaluations {} "
        "in {:.2f} s",
        g.generation, g.best, g.mean, g.median, g.viable_fraction, g.evaluations, g.seconds);
    event(generation_event(g));
    if (o_.on_generation) o_.on_generation(g, s);
  }

  Experiment e_;
  RunOptions o_;
  Evolution evolution_;
  std::string hash_;
  std::string evaluation_hash_;
  std::string csv_;
  HallOfFame hall_;
  Genome best_written_;  // the genome of best.yaml
  double best_so_far_ = -std::numeric_limits<double>::infinity();
  double search_seconds_ = 0;
  int last_checkpoint_ = -1;
  std::shared_ptr<spdlog::logger> logger_;
  int jsonl_fd_ = -1;  // evolve.jsonl
  RunDirectory* dir_ = nullptr;
};

// A new run in `dir`, locked in `locked` when it exists, else created once the seed genome is
// found. An existing run's files are then removed (`replace`: --force) or overwritten as the
// new run writes them (a resumed run that had no checkpoint). A run created here that fails
// before its experiment.yaml is written leaves nothing behind.
EvolutionState start_run(const Experiment& e, const RunOptions& o, const Components& make,
                         std::optional<RunDirectory> locked, bool replace,
                         const std::vector<std::string>& notes) {
  Run run(e, o, make);
  EvolutionState s;
  GenerationStats g;
  try {
    g = run.begin(s);
  } catch (const BatchAbandoned& a) {
    throw Interrupted(
        a.signal(), {},
        fmt::format("interrupted by {} before the run began writing; nothing was saved",
                    signal_name(a.signal())));
  }
  const Writing writing(o.stop);
  const bool fresh_dir = !locked;
  if (fresh_dir) locked.emplace(RunDirectory::create(o.dir));
  try {
    locked->write("experiment.yaml", experiment_to_yaml(e));
  } catch (...) {
    if (fresh_dir) locked->abandon();
    throw;
  }
  // The old run's files go once the new one's experiment is written: a start that fails before
  // (a full disk) leaves the old run as it was, but for experiment.yaml.
  if (replace && !fresh_dir) locked->remove_run_files(true, "experiment.yaml");
  run.attach(*locked);
  return run.fresh(std::move(s), g, notes);
}

// Whether the run of checkpoint state `s` can go on under `to` (--generations); InputError
// saying why not.
void check_extension(const EvolutionState& s, const Experiment& to, const fs::path& dir) {
  const int g = to.ga.max_generations;
  if (s.finished && s.generation - s.champion_generation >= to.ga.plateau_generations)
    throw InputError(fmt::format(
        "{}: --generations {}: the run stopped on a plateau at generation {} (no better champion "
        "for ga.plateau_generations = {}); it cannot go further; nothing changed",
        dir.string(), g, s.generation, to.ga.plateau_generations));
  if (g <= s.generation)
    throw InputError(
        fmt::format("{}: --generations {}: the run has reached generation {}; nothing changed",
                    dir.string(), g, s.generation));
}

// Sets ga.max_generations of a resumed run (--generations): the checkpoint is rewritten for the
// new experiment first, then experiment.yaml, so a crash between the two loses nothing.
void extend(Checkpoint& c, const fs::path& file, const Experiment& from, const Experiment& to,
            const RunOptions& o, RunDirectory& run_dir) {
  EvolutionState& s = c.state;
  const fs::path& dir = o.dir;
  const int g = to.ga.max_generations;
  s.finished = false;
  s.stop_reason.clear();
  c.experiment_hash = experiment_hash(to);
  run_dir.write(file.filename().string(), checkpoint_to_yaml(c));
  run_dir.write("experiment.yaml", experiment_to_yaml(to));
  if (o.on_note)
    o.on_note(fmt::format("ga.max_generations {} -> {} (--generations); {} rewritten",
                          from.ga.max_generations, g, (dir / "experiment.yaml").string()));
}

}  // namespace

std::string experiment_hash(const Experiment& e) {
  return content_hash(experiment_values_yaml(e));
}

std::string evaluation_hash(const Experiment& e) {
  Experiment copy = with_absolute_paths(e);
  copy.ga.max_generations = GaParams{}.max_generations;
  copy.ga.plateau_generations = GaParams{}.plateau_generations;
  copy.output.checkpoint_every = OutputParams{}.checkpoint_every;
  return content_hash(experiment_values_yaml(copy));
}

int run_index_seed(int base_seed, int index) {
  return static_cast<int>(
      derive_seed(static_cast<std::uint64_t>(base_seed), {static_cast<std::uint64_t>(index)}) &
      static_cast<std::uint64_t>(kMaxSeed));
}

std::string generations_csv_header() {
  return "generation,best_fitness,mean_fitness,median_fitness,std_fitness,min_fitness,"
         "best_so_far,viable_fraction,mean_genome_size,mean_cells,evaluations,seconds,"
         "evaluations_per_second\n";
}

std::string generations_csv_row(const GenerationStats& g) {
  return fmt::format(
      "{},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{},{:.3f},"
      "{:.3f}\n",
      g.generation, g.best, g.mean, g.median, g.stddev, g.min, g.best_so_far, g.viable_fraction,
      g.mean_genome_size, g.mean_cells, g.evaluations, g.seconds,
      g.seconds > 0 ? g.evaluations / g.seconds : 0.0);
}

std::string upgraded_generations_csv(const std::string& csv) {
  const std::string header = generations_csv_header();
  if (csv.rfind(header, 0) == 0) return csv;
  const auto split = [](std::string_view line) {
    std::vector<std::string> fields;
    for (std::size_t start = 0;;) {
      const std::size_t comma = line.find(',', start);
      fields.emplace_back(line.substr(start, comma - start));
      if (comma == std::string_view::npos) return fields;
      start = comma + 1;
    }
  };
  std::string_view rest = csv;
  const auto next_line = [&] {
    const std::size_t end = std::min(rest.find('\n'), rest.size());
    const std::string_view line = rest.substr(0, end);
    rest.remove_prefix(std::min(end + 1, rest.size()));
    return line;
  };
  const std::vector<std::string> old_names = split(next_line());
  std::vector<std::string> names = split(std::string_view(header).substr(0, header.size() - 1));
  std::string out = header;
  double best_so_far = -std::numeric_limits<double>::infinity();
  while (!rest.empty()) {
    const std::vector<std::string> old = split(next_line());
    std::vector<std::string> row;
    for (const std::string& name : names) {
      const auto at = std::find(old_names.begin(), old_names.end(), name);
      row.push_back(at != old_names.end() && std::size_t(at - old_names.begin()) < old.size()
                        ? old[at - old_names.begin()]
                        : "");
    }
    const auto best = std::find(names.begin(), names.end(), "best_fitness") - names.begin();
    const auto so_far = std::find(names.begin(), names.end(), "best_so_far") - names.begin();
    try {
      best_so_far = std::max(best_so_far, std::stod(row[best]));
      row[so_far] = fmt::format("{:.17g}", best_so_far);
    } catch (const std::exception&) {
    }
    out += fmt::format("{}\n", fmt::join(row, ","));
  }
  return out;
}

void check_new_run_dir(const fs::path& dir, bool force) {
  std::error_code ec;
  fs::path last = dir.lexically_normal();
  if (!last.has_filename()) last = last.parent_path();  // "runs/x/" is runs/x
  if (!fs::exists(fs::symlink_status(last, ec))) return;
  if (fs::is_symlink(fs::symlink_status(last, ec)))
    throw InputError(fmt::format(
        "{}: is a symbolic link; a run is never replaced through a link (name the folder it "
        "points to)",
        dir.string()));
  if (!is_run_directory(dir))
    throw InputError(fmt::format(
        "{}: exists and is not a run directory of animat evolve (no {} in it); choose another "
        "--out (--force replaces only run directories)",
        dir.string(), kRunMarker));
  if (!force)
    throw InputError(fmt::format(
        "{}: run directory exists (use --resume {} to continue it, or --force to replace it)",
        dir.string(), dir.string()));
}

EvolutionState run_evolution(const Experiment& e, const RunOptions& o, const Components& make) {
  check_new_run_dir(o.dir, o.force);
  check_output_dir(o.dir);  // a folder that cannot be made is refused before the seed search
  std::error_code ec;
  std::optional<RunDirectory> lock;
  // The old run stays as it is until the new one begins, locked against other processes.
  if (fs::exists(fs::symlink_status(o.dir, ec))) lock.emplace(RunDirectory::acquire(o.dir));
  return start_run(with_absolute_paths(e), o, make, std::move(lock), true, {});
}

Experiment read_run_experiment(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw InputError(fmt::format("{}: no such run directory", dir.string()));
  if (!is_run_directory(dir))
    throw InputError(fmt::format(
        "{}: not a run directory of animat evolve (no {} in it); nothing to resume, nothing "
        "changed",
        dir.string(), kRunMarker));
  const fs::path file = dir / "experiment.yaml";
  const fs::file_status st = fs::symlink_status(file, ec);
  if (!fs::exists(st))
    throw InputError(fmt::format(
        "{}: missing: the run was stopped before it wrote its experiment; nothing to resume "
        "(start it again with --force)",
        file.string()));
  if (!fs::is_regular_file(st))
    throw InputError(fmt::format(
        "{}: is {}; a run directory's files are never read through links or special files",
        file.string(), fs::is_symlink(st) ? "a symbolic link" : "not a regular file"));
  return read_experiment_file(file);
}

EvolutionState resume_evolution(const Experiment& e, const RunOptions& o, const Components& make) {
  RunDirectory lock = RunDirectory::acquire(o.dir);
  std::vector<std::string> notes;
  const auto note = [&](const std::string& n) {
    notes.push_back(n);
    if (o.on_note) o.on_note(n);
  };
  // Once the run goes on (a refusal changes nothing).
  const auto remove_stale_temporary_files = [&] {
    if (const int n = lock.remove_run_files(false))
      note(
          fmt::format("removed {} temporary file{} left by a killed process", n, n > 1 ? "s" : ""));
  };
  Experiment run_e = e;
  if (o.generations) run_e.ga.max_generations = *o.generations;
  const std::string hash = experiment_hash(e), extended_hash = experiment_hash(run_e);
  // A run begun before hashes were taken over the values alone carries the hash of its
  // experiment.yaml as written, comments included.
  const std::string file_hash = content_hash(lock.read("experiment.yaml"));
  std::vector<std::string> unusable;  // why each newer checkpoint was not used
  bool other_experiment = false;
  const std::vector<fs::path> all = lock.checkpoints();
  for (auto it = all.rbegin(); it != all.rend(); ++it) {
    Checkpoint c;
    try {
      c = parse_checkpoint(lock.read(it->filename().string()), it->string());
    } catch (const InputError& err) {
      unusable.push_back(err.what());
      continue;
    }
    const bool by_file = c.experiment_hash == file_hash;
    if (c.experiment_hash != hash && c.experiment_hash != extended_hash && !by_file) {
      other_experiment = true;
      unusable.push_back(it->string() + ": written under another experiment than experiment.yaml");
      continue;
    }
    try {
      check_checkpoint(c, e, it->string());
    } catch (const InputError& err) {
      unusable.push_back(err.what());
      continue;
    }
    const bool extending =
        run_e.ga.max_generations != e.ga.max_generations || (c.experiment_hash != hash && !by_file);
    if (extending) check_extension(c.state, run_e, o.dir);
    for (const std::string& u : unusable) note("skipped " + u);
    remove_stale_temporary_files();
    if (extending) {
      RunOptions ro = o;
      ro.on_note = note;
      const Writing writing(o.stop);
      extend(c, *it, e, run_e, ro, lock);
    }
    // A checkpoint at the run's end that is not marked finished (an edit) goes no further than
    // its experiment allows.
    if (!c.state.finished) stop_where_due(c.state, run_e.ga);
    if (c.state.finished) return c.state;
    const Writing writing(o.stop);
    Run run(run_e, o, make);
    run.attach(lock);
    return run.resumed(std::move(c), notes);
  }
  if (!all.empty()) {
    std::string why;
    for (const std::string& u : unusable) why += (why.empty() ? "" : "; ") + u;
    throw InputError(fmt::format(
        "{}: cannot resume: no usable checkpoint ({}){}; nothing changed", o.dir.string(), why,
        other_experiment ? " (experiment.yaml was changed since the run began? restore it; a "
                           "finished run goes further with --resume DIR --generations G)"
                         : ""));
  }
  // Killed before its first checkpoint: nothing of the run can be kept, so it begins again.
  remove_stale_temporary_files();
  note("no checkpoint yet (stopped before the first one): the run begins again");
  return start_run(run_e, o, make, std::move(lock), false, notes);
}

}  // namespace animat
