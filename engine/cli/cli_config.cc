#include "engine/cli/cli_config.h"

#include <fmt/format.h>

#include "base/input_error.h"
#include "engine/cli/cli_plugins.h"
#include "engine/config/experiment.h"

namespace animat {

void add_config_commands(CLI::App& app) {
  CLI::App* config = app.add_subcommand("config", "Print experiment configuration");
  auto defaults = std::make_shared<bool>(false);
  config->add_flag("--defaults", *defaults,
                   "the complete default experiment, every key with its unit and meaning");
  config->callback([defaults] {
    if (!*defaults) throw InputError("config: nothing to do (use --defaults)");
    fmt::print("{}", experiment_to_yaml(Experiment{}));
  });

  auto file = std::make_shared<std::string>();
  CLI::App* validate = app.add_subcommand("validate", "Check an experiment file (exit 0 or 2)");
  validate->add_option("file", *file, "experiment file")->required()->check(CLI::ExistingFile);
  validate->callback([file] {
    // Nothing of plugin_dirs is loaded here: validating a file never runs code it names.
    const Experiment e = read_experiment_file(*file);
    const std::vector<std::string> unchecked = check_plugin_names_unloaded(e);
    fmt::print("{}: valid experiment '{}'\n", *file, e.name);
    for (const std::string& u : unchecked)
      fmt::print(
          "{}: {} is in none of the default plugin directories; it may be in plugin_dirs, "
          "which validate does not load\n",
          *file, u);
  });
}

}  // namespace animat
