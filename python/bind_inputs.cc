// Experiments, genomes and plugins from Python.
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <algorithm>
#include <charconv>
#include <filesystem>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "base/atomic_file.h"
#include "base/input_error.h"
#include "engine/config/embedded_experiments.h"
#include "engine/config/experiment.h"
#include "engine/evaluation/command_options.h"
#include "engine/evolution/evolution.h"
#include "genome/genome_random.h"
#include "python/bindings.h"
#include "python/module_parts.h"
#include "python/option_args.h"
#include "python/signatures.h"

namespace animat::python {
namespace {

namespace py = pybind11;
namespace fs = std::filesystem;

Experiment with_set(Experiment e, const std::vector<std::string>& set) {
  apply_overrides(e, set);
  return e;
}

// One key's value as Python sees it: a number, a bool, a text or a list.
py::object field_value(const ConfigField& f) {
  return std::visit(
      [](const auto& t) -> py::object {
        using T = std::decay_t<decltype(t)>;
        if constexpr (std::is_same_v<T, EnumBinding>)
          return py::str(t.names.at(t.get()));
        else if constexpr (std::is_same_v<T, std::span<double>>)
          return py::cast(std::vector<double>(t.begin(), t.end()));
        else
          return py::cast(*t);
      },
      f.target);
}

std::vector<std::string> keys(const Experiment& e) {
  Experiment copy = e;
  std::vector<std::string> out;
  const ConfigSchema schema = experiment_schema(copy);
  for (const ConfigField& f : schema.fields()) out.push_back(f.path);
  return out;
}

py::object get(const Experiment& e, const std::string& key) {
  Experiment copy = e;
  const ConfigSchema schema = experiment_schema(copy);
  for (const ConfigField& f : schema.fields())
    if (f.path == key) return field_value(f);
  throw py::key_error(fmt::format("{}: unknown key (animat config --defaults lists them)", key));
}

py::dict plugin_dict(const PluginInfo& p) {
  py::dict d;
  d["name"] = p.name;
  d["kind"] = plugin_kind_name(p.kind);
  d["description"] = p.description;
  d["config_keys"] = p.config_keys;
  // None for a part built into the module.
  if (p.built_in) {
    d["file"] = py::none();
  } else {
    d["file"] = p.file;
  }
  return d;
}

GenomeRecord parse_genome_record(const std::string& text, const std::string& source) {
  GenomeRecord g;
  g.genome = parse_genome(text, source, &g.origin);
  g.source = source;
  return g;
}

}  // namespace

std::optional<std::string> GenomeRecord::origin_value(std::string_view key) const {
  for (const auto& [k, v] : origin)
    if (k == key) return v;
  return std::nullopt;
}

std::optional<double> GenomeRecord::recorded_fitness() const {
  const auto v = origin_value("fitness");
  double f = 0;
  if (!v || std::from_chars(v->data(), v->data() + v->size(), f).ec != std::errc())
    return std::nullopt;
  return f;
}

std::optional<std::uint64_t> GenomeRecord::evaluation_seed() const {
  const auto v = origin_value("evaluation_seed");
  std::uint64_t s = 0;
  if (!v || std::from_chars(v->data(), v->data() + v->size(), s).ec != std::errc())
    return std::nullopt;
  return s;
}

void bind_inputs(py::module_& m) {
  py::class_<Experiment>(m, "Experiment",
                         "An experiment (format: animat-experiment): every key of "
                         "`animat config --defaults`, read-only.")
      .def_readonly("name", &Experiment::name)
      .def_readonly("task", &Experiment::task)
      .def_readonly("backend", &Experiment::backend)
      .def_property_readonly("controller", [](const Experiment& e) { return e.scene.controller; })
      .def_readonly("seed", &Experiment::seed)
      .def_property_readonly("generations",
                             [](const Experiment& e) { return e.ga.max_generations; })
      .def_property_readonly("population", [](const Experiment& e) { return e.ga.population; })
      .def_readonly("source", &Experiment::source, "the file it was read from")
      .def("keys", &keys, "every key's dotted path, in the order of `animat config --defaults`")
      .def("__getitem__", &get, py::arg("key"), "the value of a key, e.g. e['physics.spring_k']")
      .def("__contains__",
           [](const Experiment& e, const std::string& key) {
             return std::ranges::count(keys(e), key) > 0;
           })
      .def("with_set", &with_set, py::arg("set"),
           "a copy with KEY=VALUE overrides applied, as --set does")
      .def("to_yaml", &experiment_to_yaml, "the complete experiment as YAML, keys commented")
      .def("__repr__", [](const Experiment& e) {
        return fmt::format("<animat.Experiment '{}' from {}>", e.name, e.source);
      });

  def_signed(
      m, "load_experiment",
      [](const fs::path& path, const std::vector<std::string>& set) {
        return with_set(read_experiment_file(path), set);
      },
      "Read an experiment file; `set` holds KEY=VALUE overrides as --set does.", py::arg("path"),
      py::arg("set") = std::vector<std::string>{});
  def_signed(
      m, "default_experiment",
      [](const std::vector<std::string>& set) {
        return with_set(parse_experiment(kQuickExperiment, "<embedded quick.yaml>", "."), set);
      },
      "The embedded default experiment (experiments/quick.yaml), what `animat evolve` runs "
      "without a FILE.",
      py::arg("set") = std::vector<std::string>{});
  def_signed(
      m, "parse_experiment",
      [](const std::string& text, const std::string& source, const fs::path& base_dir,
         const std::vector<std::string>& set) {
        return with_set(parse_experiment(text, source, base_dir), set);
      },
      "An experiment from YAML text; file names in it resolve against base_dir.", py::arg("text"),
      py::arg("source") = "<string>", py::arg("base_dir") = fs::path("."),
      py::arg("set") = std::vector<std::string>{});

  def_signed(
      m, "load_genome",
      [](const fs::path& path) {
        return parse_genome_record(read_file(path, kMaxGenomeBytes), path.string());
      },
      "Read a genome file (champion.yaml, experiments/genomes/*.yaml).", py::arg("path"));
  def_signed(m, "parse_genome", &parse_genome_record, "A genome from YAML text.", py::arg("text"),
             py::arg("source") = "<string>");
  def_signed(
      m, "random_genome",
      [](py::handle seed_arg, py::handle index_arg) {
        const std::uint64_t seed = unsigned_arg(options::kGenomeSeed, seed_arg);
        const std::uint64_t index = unsigned_arg(options::kGenomeIndex, index_arg);
        GenomeRecord g;
        g.genome = random_genome_at(RandomGenomeParams{}, seed, index);
        g.source = fmt::format("<random genome {} of seed {}>", index, seed);
        return g;
      },
      "Random genome `index` of `seed`, as `animat genome --random --seed S --index K`.",
      py::arg("seed"), py::arg("index") = 0);
  def_signed(
      m, "seed_trial",
      [](const Experiment& e, int trial) {
        if (trial < 0) throw InputError(fmt::format("trial: {} is below 0", trial));
        const Individual ind = seed_trial(e, trial);
        GenomeRecord g;
        g.genome = ind.genome;
        g.origin = {{"seed", std::to_string(e.seed)},
                    {"evaluation_seed", std::to_string(ind.eval_seed)}};
        g.source = fmt::format("<seed trial {} of seed {}>", trial, e.seed);
        return g;
      },
      "Random genome `trial` of the seed search of a run of the experiment (its seed: "
      "e.with_set(['seed=S'])), with its evaluation seed; the seed genome is the first viable "
      "trial.",
      py::arg("experiment"), py::arg("trial"));

  def_signed(
      m, "plugins",
      [] {
        const auto in_use = plugins_in_use();
        py::list out;
        for (const PluginInfo& p : plugins().plugins()) out.append(plugin_dict(p));
        return out;
      },
      "The parts: name, kind, description, config_keys, file (None where built in).");
  def_signed(
      m, "skipped_plugins",
      [] {
        const auto in_use = plugins_in_use();
        return plugins().problems();
      },
      "The files of the plugin folders that were not loaded, as 'FILE: reason'.");
  def_signed(
      m, "load_plugins",
      [](const fs::path& dir) {
        py::list out;
        for (const PluginInfo* p : load_plugin_dir(dir)) out.append(plugin_dict(*p));
        return out;
      },
      "Load the plugin libraries (*.so) of a folder; returns the plugins it added.",
      py::arg("dir"));
}

}  // namespace animat::python
