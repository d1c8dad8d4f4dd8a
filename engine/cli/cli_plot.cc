#include "engine/cli/cli_plot.h"

#include "base/atomic_file.h"
#include "engine/view/fitness_plot.h"

namespace animat {
namespace {

struct PlotOptions {
  std::vector<std::string> run_dirs;
  std::string svg;
  std::string title;
};

}  // namespace

void add_plot_command(CLI::App& app) {
  auto o = std::make_shared<PlotOptions>();
  CLI::App* cmd = app.add_subcommand(
      "plot",
      "Plot fitness against generation: of one run (best so far, best, mean with its spread, "
      "median) or of several (each run's best so far, their median and range)");
  cmd->add_option("run_dir", o->run_dirs, "run directories written by animat evolve")->required();
  cmd->add_option("--svg", o->svg, "the SVG file to write (replaced atomically)")->required();
  cmd->add_option("--title", o->title,
                  "title (default: fitness over generations, RUN_DIR (experiment name); several "
                  "runs: best fitness so far, N runs)");
  // The whole chart is built before the file is touched, so bad input leaves OUT as it was.
  cmd->callback([o] {
    check_output_file(o->svg);
    write_file_atomic(o->svg, fitness_plot_svg({o->run_dirs.begin(), o->run_dirs.end()}, o->title));
  });
}

}  // namespace animat
