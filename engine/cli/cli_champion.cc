#include "engine/cli/cli_champion.h"

#include <charconv>
#include <filesystem>
#include <system_error>

#include <fmt/format.h>

#include "base/atomic_file.h"
#include "base/input_error.h"
#include "engine/cli/cli_plugins.h"
#include "engine/config/embedded_experiments.h"
#include "engine/evaluation/experiment_scene.h"
#include "engine/evaluation/in_process_grn.h"
#include "engine/evolution/evolution_checkpoint.h"
#include "engine/evolution/evolution_run.h"
#include "genome/genome_file.h"

namespace animat {
namespace {

namespace fs = std::filesystem;

// The value of an origin key, and where it is in the file.
struct OriginValue {
  std::string value, at;
};

std::optional<OriginValue> origin_value(const GenomeOrigin& origin,
                                        const std::vector<std::string>& at, std::string_view key) {
  for (std::size_t i = 0; i < origin.size(); ++i)
    if (origin[i].first == key) return OriginValue{origin[i].second, at[i]};
  return std::nullopt;
}

}  // namespace

void add_champion_options(CLI::App& cmd, ChampionOptions& o) {
  cmd.add_option("genome", o.genome, "genome file, e.g. RUN_DIR/champion.yaml")
      ->required()
      ->check(CLI::ExistingFile);
  cmd.add_option("--experiment", o.experiment,
                 "experiment YAML (default: experiment.yaml beside the genome, else the file "
                 "the genome's origin.experiment names, else the embedded quick experiment)")
      ->check(CLI::ExistingFile);
  cmd.add_option("--set", o.set, "override an experiment key, KEY=VALUE (repeatable)");
  cmd.add_option("--eval-seed", o.eval_seed,
                 "seed placing the food particles (default: the champion's evaluation_seed)");
  add_allow_plugin_dirs_flag(cmd);
}

Champion load_champion(const ChampionOptions& o) {
  Champion c;
  GenomeOrigin origin;
  std::vector<std::string> at;
  c.genome = parse_genome(read_file(o.genome, kMaxGenomeBytes), o.genome, &origin, &at);
  const fs::path beside = fs::path(o.genome).parent_path() / "experiment.yaml";
  fs::path file;
  if (!o.experiment.empty()) {
    file = o.experiment;
  } else if (std::error_code ec; fs::exists(beside, ec)) {
    file = beside;
  } else if (const auto named = origin_value(origin, at, "experiment")) {
    // A shipped genome names the experiment it was evolved under, relative to itself.
    file = fs::path(o.genome).parent_path() / named->value;
    if (!fs::is_regular_file(file, ec))
      throw InputError(
          fmt::format("{}: origin.experiment: no such file: {}", named->at, file.string()));
  }
  c.experiment = file.empty() ? parse_experiment(kQuickExperiment, "<embedded quick.yaml>", ".")
                              : read_experiment_file(file);
  // Champions written before hashes were taken over the values alone carry the hash of their
  // run's experiment.yaml as written.
  const std::string file_hash = file.empty() ? "" : content_hash(read_file(file));
  apply_overrides(c.experiment, o.set);
  check_plugin_names(c.experiment);
  if (const auto seed = origin_value(origin, at, "evaluation_seed")) {
    const std::string& v = seed->value;
    const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), c.eval_seed);
    if (ec != std::errc() || end != v.data() + v.size())
      throw InputError(
          fmt::format("{}: origin.evaluation_seed: expected a whole number in [0, 2^64), got '{}'",
                      seed->at, v));
  }
  if (o.eval_seed) c.eval_seed = *o.eval_seed;
  const auto hash = origin_value(origin, at, "experiment_hash");
  const auto fitness = origin_value(origin, at, "fitness");
  // The evaluation hash leaves out when the GA stops (a --generations run's champion replays
  // under its experiment); champions written before it carry the whole experiment's hash.
  // One experiment file serves every seed: a champion's hash holds its run's seed (origin.seed).
  std::string seeded_hash;
  if (const auto seed = origin_value(origin, at, "seed")) {
    Experiment x = c.experiment;
    const std::string& v = seed->value;
    const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), x.seed);
    if (ec == std::errc() && end == v.data() + v.size()) {
      seeded_hash = evaluation_hash(x);
      c.run_seed = x.seed;
    }
  }
  if (hash && hash->value != evaluation_hash(c.experiment) &&
      hash->value != experiment_hash(c.experiment) && hash->value != file_hash &&
      hash->value != seeded_hash) {
    fmt::print(stderr,
               "animat: note: {} was evolved under another experiment than {}; its recorded "
               "fitness does not apply\n",
               o.genome, c.experiment.source);
  } else if (fitness && !o.eval_seed) {
    double f = 0;
    const std::string& v = fitness->value;
    const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), f);
    if (ec == std::errc() && end == v.data() + v.size()) c.recorded_fitness = f;
  }
  return c;
}

std::string recorded_fitness_note(double recorded, double now) {
  if (recorded == now) return fmt::format("recorded {:.6g}: identical", recorded);
  return fmt::format("recorded {:.17g}, now {:.17g}: DIFFERENT", recorded, now);
}

const Components& champion_components(const Experiment& e) {
  static const InProcessGrn components(plugins_for(e));
  return components;
}

}  // namespace animat
