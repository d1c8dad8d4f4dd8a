#include "engine/evolution/hall_of_fame.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>

#include <fmt/format.h>

#include "base/input_error.h"
#include "base/yaml_reader.h"
#include "genome/genome_file.h"

namespace animat {

std::string champion_line(const FameEntry& e) {
  return fmt::format("- {{generation: {}, fitness: {:.17g}, evaluation_seed: {}, genome: {}}}\n",
                     e.generation, e.fitness, e.eval_seed, genome_to_flow_yaml(e.genome));
}

std::vector<FameEntry> parse_fame_entries(std::string_view text, std::string_view source) {
  const YamlReader rd{source};
  const YAML::Node root = rd.load(text);
  std::vector<FameEntry> out;
  if (root.IsNull()) return out;
  if (!root.IsSequence()) rd.fail(root.Mark(), "", "expected a list of entries");
  for (std::size_t i = 0; i < root.size(); ++i) {
    const YAML::Node n = root[i];
    const std::string key = fmt::format("[{}]", i);
    if (!n.IsMap())
      rd.fail(n.Mark(), key, "expected {generation, fitness, evaluation_seed, genome}");
    rd.check_keys(n, key, {"generation", "fitness", "evaluation_seed", "genome"});
    const auto need = [&](const char* name) {
      const YAML::Node v = n[name];
      if (!v) rd.fail(n.Mark(), key + "." + name, "missing");
      return v;
    };
    // A whole number in [0, max], from its text.
    const auto whole = [&](const char* name, std::uint64_t max) {
      const YAML::Node v = need(name);
      const std::string t = rd.scalar(v, key + "." + name);
      std::uint64_t x = 0;
      const auto [ptr, err] = std::from_chars(t.data(), t.data() + t.size(), x);
      if (err != std::errc() || ptr != t.data() + t.size() || t.empty() || x > max)
        rd.fail(v.Mark(), key + "." + name,
                fmt::format("expected a whole number in [0, {}], got '{}'", max, t));
      return x;
    };
    FameEntry e;
    e.generation = static_cast<int>(whole("generation", 1 << 30));
    e.fitness = rd.number(need("fitness"), key + ".fitness");
    e.eval_seed = whole("evaluation_seed", ~std::uint64_t{0});
    const YAML::Node g = need("genome");
    YAML::Emitter flow;  // scalars keep their text, so the coordinates read back exactly
    flow << YAML::Flow << g;
    e.genome = parse_genome(flow.c_str(), fmt::format("{}:{}:{}: {}.genome", source,
                                                      g.Mark().line + 1, g.Mark().column + 1, key));
    out.push_back(std::move(e));
  }
  return out;
}

std::string_view complete_champion_lines(std::string_view text) {
  const std::size_t end = text.rfind('\n');
  return end == std::string_view::npos ? std::string_view{} : text.substr(0, end + 1);
}

std::string champions_up_to(std::string_view text, int last) {
  text = complete_champion_lines(text);
  std::string out;
  while (!text.empty()) {
    const std::size_t end = std::min(text.find('\n'), text.size());
    const std::string_view line = text.substr(0, end);
    text.remove_prefix(std::min(end + 1, text.size()));
    constexpr std::string_view head = "- {generation: ";
    if (line.substr(0, head.size()) != head) continue;
    const std::string_view rest = line.substr(head.size());
    int g = -1;
    const auto [ptr, err] = std::from_chars(rest.data(), rest.data() + rest.size(), g);
    if (err == std::errc() && g <= last) out += std::string(line) + "\n";
  }
  return out;
}

bool HallOfFame::contains(const Genome& genome) const {
  return std::any_of(entries_.begin(), entries_.end(),
                     [&](const FameEntry& e) { return e.genome == genome; });
}

bool HallOfFame::add(const Genome& genome, int generation, const Evaluation& held_out) {
  // Every number of the hall goes into checkpoints, whose readers take finite ones only.
  if (!held_out.viable || !(std::abs(held_out.fitness) <= 1e300) || contains(genome)) return false;
  entries_.push_back({generation, held_out.fitness, held_out_seed_, genome});
  // Best first; among equals the earlier generation.
  std::stable_sort(entries_.begin(), entries_.end(), [](const FameEntry& a, const FameEntry& b) {
    return a.fitness > b.fitness || (a.fitness == b.fitness && a.generation < b.generation);
  });
  if (entries_.size() > std::size_t(kHallOfFameSize)) entries_.resize(kHallOfFameSize);
  return true;
}

std::string fame_yaml(const std::vector<FameEntry>& entries) {
  std::string out = fmt::format(
      "# The {} best genomes of the run's champions.yaml (distinct), best first, each scored on "
      "the run's held-out food placements (its evaluation_seed, the same for every entry); "
      "animat genome --from-run DIR --rank K\n",
      kHallOfFameSize);
  for (const FameEntry& e : entries) out += champion_line(e);
  return entries.empty() ? out + "[]\n" : out;
}

std::string HallOfFame::to_yaml() const {
  return fame_yaml(entries_);
}

}  // namespace animat
