#include "engine/cli/cli_plot.h"

#include "base/atomic_file.h"
#include "engine/view/fitness_plot.h"

namespace animat {
namespace {

struct PlotOptions {
  std::string run_dir;
  std::string svg;
  std::string title;
};

}  // namespace

void add_plot_command(CLI::App& app) {
  auto o = std::make_shared<PlotOptions>();
  CLI::App* cmd = app.add_subcommand(
      "plot", "Plot best, mean and median fitness against generation of an evolution run");
  cmd->add_option("run_dir", o->run_dir, "run directory written by animat evolve")->required();
  cmd->add_option("--svg", o->svg, "the SVG file to write (replaced atomically)")->required();
  cmd->add_option("--title", o->title,
                  "title (default: fitness over generations, RUN_DIR (experiment name))");
  // The whole chart is built before the file is touched, so bad input leaves OUT as it was.
  cmd->callback([o] {
    check_output_file(o->svg);
    write_file_atomic(o->svg, fitness_plot_svg(o->run_dir, o->title));
  });
}

}  // namespace animat
