#include "engine/evolution/evolution_checkpoint.h"

#include <charconv>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "base/input_error.h"
#include "base/yaml_reader.h"
#include "genome/genome_file.h"

namespace animat {
namespace {

// Block scalars keep embedded files (genomes, CSV) verbatim, indented under their key.
std::string block(std::string_view text, int indent) {
  const std::string pad(indent, ' ');
  std::string out = "|\n";
  std::size_t pos = 0;
  while (pos < text.size()) {
    const std::size_t end = std::min(text.find('\n', pos), text.size());
    out += pad + std::string(text.substr(pos, end - pos)) + "\n";
    pos = end + 1;
  }
  return out;
}

std::string individual_yaml(const Individual& ind, int indent) {
  const std::string pad(indent, ' ');
  const Evaluation& e = ind.eval;
  std::string out;
  out += fmt::format("{}fitness: {}\n", pad, shortest_double(e.fitness));
  out += fmt::format("{}viable: {}\n", pad, e.viable ? "true" : "false");
  out += fmt::format("{}reason: {}\n", pad, yaml_double_quoted(e.reason));
  out += fmt::format("{}displacement: {}\n", pad, shortest_double(e.displacement));
  out += fmt::format("{}remaining: [{}, {}, {}, {}]\n", pad, shortest_double(e.remaining[0]),
                     shortest_double(e.remaining[1]), shortest_double(e.remaining[2]),
                     shortest_double(e.remaining[3]));
  out += fmt::format("{}food_steps: [{}, {}, {}, {}]\n", pad, e.food_steps[0], e.food_steps[1],
                     e.food_steps[2], e.food_steps[3]);
  out += fmt::format("{}cells: {}\n", pad, e.cells);
  out += fmt::format("{}simulated_steps: {}\n", pad, e.simulated_steps);
  out += fmt::format("{}eval_seed: {}\n", pad, ind.eval_seed);
  out += fmt::format("{}genome: {}", pad, block(genome_to_yaml(ind.genome), indent + 2));
  return out;
}

class Reader : public YamlReader {
 public:
  using YamlReader::YamlReader;

  const YAML::Node need(const YAML::Node& map, const std::string& key,
                        const std::string& path) const {
    const YAML::Node n = map[key];
    if (!n) fail(map.Mark(), path, "missing");
    return n;
  }
  long long whole(const YAML::Node& map, const std::string& key, const std::string& path) const {
    const YAML::Node n = need(map, key, path);
    const double v = number(n, path);
    if (std::fabs(v) > 0x1p53 || v != std::floor(v))
      fail(n.Mark(), path, "expected a whole number of at most 2^53");
    return static_cast<long long>(v);
  }
  // 64-bit seeds exceed a double's exact integers: parsed from the text.
  std::uint64_t seed(const YAML::Node& n, const std::string& path) const {
    const std::string s = scalar(n, path);
    std::uint64_t v = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc() || end != s.data() + s.size())
      fail(n.Mark(), path, "expected a whole number in [0, 2^64)");
    return v;
  }
  bool flag(const YAML::Node& map, const std::string& key, const std::string& path) const {
    const std::string s = scalar(need(map, key, path), path);
    if (s != "true" && s != "false") fail(map[key].Mark(), path, "expected true or false");
    return s == "true";
  }

  Individual individual(const YAML::Node& n, const std::string& path) const {
    if (!n.IsMap()) fail(n.Mark(), path, "expected a mapping");
    Individual ind;
    Evaluation& e = ind.eval;
    e.fitness = number(need(n, "fitness", path + ".fitness"), path + ".fitness");
    e.viable = flag(n, "viable", path + ".viable");
    e.reason = scalar(need(n, "reason", path + ".reason"), path + ".reason");
    e.displacement =
        number(need(n, "displacement", path + ".displacement"), path + ".displacement");
    const YAML::Node rem = need(n, "remaining", path + ".remaining");
    const YAML::Node steps = need(n, "food_steps", path + ".food_steps");
    if (!rem.IsSequence() || rem.size() != kNumFoodTests)
      fail(rem.Mark(), path + ".remaining", "expected 4 numbers");
    if (!steps.IsSequence() || steps.size() != kNumFoodTests)
      fail(steps.Mark(), path + ".food_steps", "expected 4 numbers");
    for (int k = 0; k < kNumFoodTests; ++k) {
      e.remaining[k] = number(rem[k], path + ".remaining");
      const double fs = number(steps[k], path + ".food_steps");
      if (fs < 0 || fs > std::numeric_limits<int>::max() || fs != std::floor(fs))
        fail(steps[k].Mark(), path + ".food_steps", "expected whole numbers of steps");
      e.food_steps[k] = static_cast<int>(fs);
    }
    const long long cells = whole(n, "cells", path + ".cells");
    if (cells < 0 || cells > std::numeric_limits<int>::max())
      fail(n["cells"].Mark(), path + ".cells", "out of range");
    e.cells = static_cast<int>(cells);
    e.simulated_steps = whole(n, "simulated_steps", path + ".simulated_steps");
    ind.eval_seed = seed(need(n, "eval_seed", path + ".eval_seed"), path + ".eval_seed");
    const YAML::Node g = need(n, "genome", path + ".genome");
    ind.genome = parse_genome(scalar(g, path + ".genome"), source() + " " + path + ".genome");
    return ind;
  }
};

constexpr std::string_view kChecksumKey = "checksum: ";

}  // namespace

std::string content_hash(std::string_view text) {
  std::uint64_t h = 1469598103934665603ull;
  for (const unsigned char c : text) h = (h ^ c) * 1099511628211ull;
  return fmt::format("{:016x}", h);
}

std::string checkpoint_to_yaml(const Checkpoint& c) {
  const EvolutionState& s = c.state;
  std::string out = fmt::format(
      "# animat checkpoint: the whole state of an evolution run after a generation\n"
      "format: animat-checkpoint\nversion: {}\nexperiment_hash: {}\ngeneration: {}\n"
      "seed_trial: {}\nfinished: {}\nstop_reason: {}\nchampion_generation: {}\n",
      kCheckpointFormatVersion, yaml_double_quoted(c.experiment_hash), s.generation, s.seed_trial,
      s.finished ? "true" : "false", yaml_double_quoted(s.stop_reason), s.champion_generation);
  out += "champion:\n" + individual_yaml(s.champion, 2);
  out += "population:\n";
  for (const Individual& ind : s.population) {
    std::string one = individual_yaml(ind, 4);
    one.replace(0, 4, "  - ");  // the first line opens the list item
    out += one;
  }
  out += "generations_csv: " + block(c.generations_csv, 2);
  if (c.hall_of_fame) out += "hall_of_fame: " + block(fame_yaml(*c.hall_of_fame), 2);
  // Of everything above it, so a file edited by hand or damaged is refused.
  return out + std::string(kChecksumKey) + content_hash(out) + "\n";
}

Checkpoint parse_checkpoint(std::string_view text, std::string_view source) {
  const Reader rd(source);
  const YAML::Node root = rd.load(text);
  if (!root.IsMap()) rd.fail(root.Mark(), "file", "expected a checkpoint mapping");
  rd.check_keys(root, "",
                {"format", "version", "experiment_hash", "generation", "seed_trial", "finished",
                 "stop_reason", "champion_generation", "champion", "population", "generations_csv",
                 "hall_of_fame", "checksum"});
  rd.check_header(root, "animat-checkpoint", kCheckpointFormatVersion);
  if (rd.number(root["version"], "version") < kCheckpointFormatVersion)
    rd.fail(root["version"].Mark(), "version",
            fmt::format("version {} checkpoints have no checksum and cannot be told from an "
                        "edited file; this animat reads version {}",
                        root["version"].Scalar(), kCheckpointFormatVersion));
  {
    const YAML::Node sum = rd.need(root, "checksum", "checksum");
    const std::size_t at = text.rfind(std::string("\n") + std::string(kChecksumKey));
    if (at == std::string_view::npos) rd.fail(sum.Mark(), "checksum", "expected as the last line");
    const std::string expected = content_hash(text.substr(0, at + 1));
    if (rd.scalar(sum, "checksum") != expected)
      rd.fail(sum.Mark(), "checksum",
              fmt::format("{} does not match the content ({}): the file was edited or damaged",
                          sum.Scalar(), expected));
  }
  Checkpoint c;
  EvolutionState& s = c.state;
  c.experiment_hash =
      rd.scalar(rd.need(root, "experiment_hash", "experiment_hash"), "experiment_hash");
  const auto count = [&](const char* key) {
    const long long v = rd.whole(root, key, key);
    if (v < 0 || v > std::numeric_limits<int>::max())
      rd.fail(root[key].Mark(), key, fmt::format("{} is not between 0 and 2^31 - 1", v));
    return static_cast<int>(v);
  };
  s.generation = count("generation");
  s.seed_trial = count("seed_trial");
  s.finished = rd.flag(root, "finished", "finished");
  s.stop_reason = rd.scalar(rd.need(root, "stop_reason", "stop_reason"), "stop_reason");
  s.champion_generation = count("champion_generation");
  s.champion = rd.individual(rd.need(root, "champion", "champion"), "champion");
  const YAML::Node pop = rd.need(root, "population", "population");
  if (!pop.IsSequence() || pop.size() == 0)
    rd.fail(pop.Mark(), "population", "expected a list of individuals");
  for (std::size_t i = 0; i < pop.size(); ++i)
    s.population.push_back(rd.individual(pop[i], fmt::format("population[{}]", i)));
  c.generations_csv =
      rd.scalar(rd.need(root, "generations_csv", "generations_csv"), "generations_csv");
  if (const YAML::Node h = root["hall_of_fame"])
    c.hall_of_fame =
        parse_fame_entries(rd.scalar(h, "hall_of_fame"), fmt::format("{}: hall_of_fame", source));
  if (s.champion_generation > s.generation)
    rd.fail(root["champion_generation"].Mark(), "champion_generation",
            "is not between 0 and generation");
  return c;
}

}  // namespace animat

namespace animat {

void check_checkpoint(const Checkpoint& c, const Experiment& e, std::string_view source) {
  const EvolutionState& s = c.state;
  const GaParams& ga = e.ga;
  const auto refuse = [&](std::string_view key, const std::string& what) {
    throw InputError(
        fmt::format("{}: {}: {}; not a checkpoint of this run's experiment", source, key, what));
  };
  if (static_cast<int>(s.population.size()) != ga.population)
    refuse("population", fmt::format("{} individuals, but ga.population is {}", s.population.size(),
                                     ga.population));
  if (s.generation > ga.max_generations)
    refuse("generation",
           fmt::format("{} is past ga.max_generations = {}", s.generation, ga.max_generations));
  if (s.seed_trial >= ga.seed_trials)
    refuse("seed_trial",
           fmt::format("{} is past ga.seed_trials = {}", s.seed_trial, ga.seed_trials));
}

}  // namespace animat
