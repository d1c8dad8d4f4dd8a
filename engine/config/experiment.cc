#include "engine/config/experiment.h"

#include <algorithm>
#include <filesystem>
#include <numeric>

#include <fmt/format.h>

#include "base/atomic_file.h"
#include "base/input_error.h"
#include "base/yaml_reader.h"
#include "engine/body/body_file.h"
#include "genome/genome_file.h"

namespace animat {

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
  SchemaKeys keys(s);
  e.describe(keys);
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

void apply_overrides(Experiment& e, const std::vector<std::string>& assignments,
                     const std::string& option) {
  const ConfigSchema schema = experiment_schema(e);
  for (const std::string& a : assignments) {
    schema.assign(a, option);
    e.where[a.substr(0, a.find('='))] = option;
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
  // The name is the default run folder's name (runs/NAME/...): one folder, never a path.
  const bool control = std::any_of(e.name.begin(), e.name.end(),
                                   [](char c) { return static_cast<unsigned char>(c) < 0x20; });
  // 200 bytes leave room for "-seedN" within a file system's 255.
  if (e.name.empty() || e.name == "." || e.name == ".." || e.name.size() > 200 ||
      e.name.find_first_of("/\\") != std::string::npos || control)
    fail({"name"}, fmt::format("'{}' cannot name a run folder (one folder name of at most 200 "
                               "bytes: no '/' or '\\', not '.' or '..', no control characters)",
                               e.name));
  // Files the scene reads: a missing or special one is refused before any work (a FIFO would
  // hang the reader).
  const auto check_input = [&](const std::string& key, const std::string& file) {
    if (file.empty()) return;
    const std::filesystem::path p = e.resolve(file);
    std::error_code ec;
    const std::filesystem::file_status st = std::filesystem::status(p, ec);
    if (!std::filesystem::exists(st)) fail({key}, fmt::format("{}: no such file", p.string()));
    if (!std::filesystem::is_regular_file(st))
      fail({key}, fmt::format("{}: not a regular file", p.string()));
    // And it must read as what it is named for.
    try {
      if (key == "scene.genome") {
        read_genome_file(p);
      } else if (const int cells = read_body_file(p).num_cells();
                 cells > e.model.development.max_cells) {
        // Every buffer of a simulation is sized by max_cells: a larger body cannot start.
        fail({key, "development.max_cells"},
             fmt::format("{} has {} cells, more than development.max_cells ({})", p.string(), cells,
                         e.model.development.max_cells));
      }
    } catch (const InputError& err) {
      fail({key}, err.what());
    }
  };
  if (e.scene.start == SceneStart::kBody) check_input("scene.body", e.scene.body);
  check_input("scene.genome", e.scene.genome);
  if (e.crossval.horizons.empty()) fail({"crossval.horizons"}, "empty: give at least one step");
  if (e.scene.start == SceneStart::kZygote && e.scene.controller == "waveform")
    fail({"scene.controller", "scene.start"},
         "a zygote needs the GRN controller (waveforms never divide)");
  if (e.scene.start == SceneStart::kBody && e.scene.body.empty() && e.scene.rows.empty())
    fail({"scene.rows", "scene.body", "scene.start"},
         "empty (an adult body needs scene.body or scene.rows)");
  // Every buffer of a simulation is sized by max_cells: a larger body cannot start.
  if (e.scene.start == SceneStart::kBody && e.scene.body.empty()) {
    const long cells = std::accumulate(e.scene.rows.begin(), e.scene.rows.end(), 0L);
    if (cells > e.model.development.max_cells)
      fail({"scene.rows", "scene.start", "development.max_cells"},
           fmt::format("the body of scene.rows has {} cells, more than development.max_cells ({})",
                       cells, e.model.development.max_cells));
  }
  if (e.crossval.backends.size() < 2) fail({"crossval.backends"}, "needs at least two backends");
  for (std::size_t i = 0; i < e.crossval.backends.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (e.crossval.backends[i] == e.crossval.backends[j])
        fail({"crossval.backends"},
             fmt::format("'{}' is named twice: a backend compared with itself measures nothing",
                         e.crossval.backends[i]));
  for (std::size_t i = 1; i < e.crossval.horizons.size(); ++i)
    if (e.crossval.horizons[i] <= e.crossval.horizons[i - 1])
      fail({"crossval.horizons"}, fmt::format("expected increasing steps, got {} after {}",
                                              e.crossval.horizons[i], e.crossval.horizons[i - 1]));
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
  // A run writes its experiment out with every key and absolute paths (experiment.yaml), and
  // reads it back on a resume: what it writes must be within what its readers take.
  const std::size_t written = experiment_to_yaml(with_absolute_paths(e)).size();
  if (written > kMaxExperimentBytes)
    fail({"crossval.horizons", "scene.rows", "crossval.backends", "plugin_dirs"},
         fmt::format("written out with every key, as a run's experiment.yaml, the experiment is "
                     "{} bytes, more than the {} an experiment file may have; shorten its lists",
                     written, kMaxExperimentBytes));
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
