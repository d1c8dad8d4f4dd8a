#include "engine/cli_champion.h"

#include <charconv>
#include <filesystem>
#include <system_error>

#include <fmt/format.h>

#include "engine/cli_plugins.h"
#include "engine/embedded_experiments.h"
#include "engine/evolution_run.h"
#include "engine/experiment_scene.h"
#include "genome/atomic_file.h"
#include "genome/genome_file.h"
#include "genome/input_error.h"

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

class InProcessGrn final : public Components {
 public:
  explicit InProcessGrn(const Components& c) : c_(c) {}
  std::unique_ptr<PhysicsBackend> backend(std::string_view name,
                                          const Experiment& e) const override {
    return c_.backend(name, e);
  }
  std::unique_ptr<CellController> controller(std::string_view name, const Experiment& e,
                                             const Genome& genome) const override {
    if (name == "grn")
      return make_grn_controller(decode(genome, e.model.grn, e.skips.prune_grn), e.model);
    return c_.controller(name, e, genome);
  }
  TaskRules task(std::string_view name, const Experiment& e) const override {
    return c_.task(name, e);
  }

 private:
  const Components& c_;
};

}  // namespace

void add_champion_options(CLI::App& cmd, ChampionOptions& o) {
  cmd.add_option("genome", o.genome, "genome file, e.g. RUN_DIR/champion.yaml")
      ->required()
      ->check(CLI::ExistingFile);
  cmd.add_option("--experiment", o.experiment,
                 "experiment YAML (default: experiment.yaml beside the genome, else the "
                 "embedded quick experiment)")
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
  if (!o.experiment.empty())
    c.experiment = read_experiment_file(o.experiment);
  else if (std::error_code ec; fs::exists(beside, ec))
    c.experiment = read_experiment_file(beside);
  else
    c.experiment = parse_experiment(kQuickExperiment, "<embedded quick.yaml>", ".");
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
  if (hash && hash->value != evaluation_hash(c.experiment) &&
      hash->value != experiment_hash(c.experiment)) {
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

const Components& champion_components(const Experiment& e) {
  static const InProcessGrn components(plugins_for(e));
  return components;
}

}  // namespace animat
