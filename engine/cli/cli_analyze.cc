#include "engine/cli/cli_analyze.h"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>

#include <fmt/format.h>

#include "base/atomic_file.h"
#include "base/input_error.h"
#include "base/provenance.h"
#include "engine/cli/cli_champion.h"
#include "engine/evaluation/experiment_scene.h"
#include "engine/studies/turning_analysis.h"
#include "engine/view/body_svg.h"
#include "engine/view/svg_chart.h"

namespace animat {
namespace {

namespace fs = std::filesystem;

struct AnalyzeOptions {
  ChampionOptions champion;
  std::string out;
  TurningOptions turning;
  int window = 300;
};

// Fig 7: the change of every cell's average activation, drawn on the body moving upward.
std::string activation_change_svg(const TurningAnalysis& a, double cell_radius,
                                  const std::string& title) {
  const std::vector<double> left = a.change_to_front(FoodSide::kLeft);
  const std::vector<double> right = a.change_to_front(FoodSide::kRight);
  double scale = 0;
  for (const double d : left) scale = std::max(scale, std::abs(d));
  for (const double d : right) scale = std::max(scale, std::abs(d));
  std::vector<BodyPicture> pictures(2);
  const std::vector<double>* change[2] = {&left, &right};
  const char* labels[2] = {"food left -> front", "food right -> front"};
  for (int k = 0; k < 2; ++k) {
    BodyPicture& b = pictures[k];
    b.x = a.x;
    b.y = a.y;
    b.topology = &a.topology;
    for (const double d : *change[k]) b.fill.push_back(change_color(d, scale));
    b.cell_radius = cell_radius;
    b.label = labels[k];
    b.up = std::pair(a.heading_x, a.heading_y);
  }
  return body_svg(
      pictures, 320, 320,
      fmt::format("{}: change in average activation (full colour = {:.3g})", title, scale));
}

// Fig 8: the three correlations over the first `window` steps of the left turn.
std::string turn_correlation_svg(const TurningAnalysis& a, int window, const std::string& title) {
  Chart c;
  c.title = fmt::format("{}: Spearman correlation with distance to food, food 60° left", title);
  c.x.label = "step with food";
  c.y.label = "Spearman's rho over the cells";
  const auto series = [&](const char* name, const char* color, auto value) {
    ChartSeries s{.name = name, .color = color};
    for (const TurnCorrelation& t : a.turn[0])
      if (t.step <= window) s.points.push_back({static_cast<double>(t.step), value(t)});
    c.series.push_back(std::move(s));
  };
  series("expansion", "#d62728", [](const TurnCorrelation& t) { return t.expansion; });
  series("contraction", "#1f77b4", [](const TurnCorrelation& t) { return t.contraction; });
  series("activation", "#000000", [](const TurnCorrelation& t) { return t.activation; });
  c.references.push_back({.value = 0.0, .vertical = false});
  const auto reached = std::ranges::find_if(a.turn[0], &TurnCorrelation::reached);
  if (reached != a.turn[0].end() && reached->step <= window)
    c.references.push_back({.value = static_cast<double>(reached->step), .label = "food reached"});
  return chart_svg(c);
}

void run_analyze(const AnalyzeOptions& o) {
  check_output_files(o.out,
                     {"activation_change.csv", "activation_change.svg", "turn_correlation.csv",
                      "turn_correlation.svg", "product_correlation.csv"});
  const Champion ch = load_champion(o.champion);
  const Experiment& e = ch.experiment;
  // Food beyond the signal's range is not sensed: Fig 7 would show no change at all.
  if (o.turning.distance >= e.model.food.range)
    fmt::print(stderr,
               "animat: warning: --distance {:g} u is not inside food.range ({:g} u) of {}: the "
               "body senses no food there, and Fig 7 shows no change\n",
               o.turning.distance, e.model.food.range, e.name);
  const Components& c = champion_components(e);
  BodySimulation sim(e.model, c.backend(e.backend, e),
                     c.controller(e.scene.controller, e, ch.genome));
  if (e.scene.start == SceneStart::kZygote) {
    sim.start_zygote();
    if (!sim.develop())
      throw InputError(fmt::format("{}: unstable in development: {}", o.champion.genome,
                                   sim.instability()->describe()));
  } else {
    sim.start_adult(scene_body(e));
  }
  TurningOptions turning = o.turning;
  turning.eval_seed = ch.eval_seed;
  const TurningAnalysis a = analyze_turning(sim, e.model, turning);
  if (a.instability)
    throw InputError(fmt::format("{}: unstable during the analysis: {}", o.champion.genome,
                                 a.instability->describe()));
  const std::string title = fs::path(o.champion.genome).filename().string();
  create_output_dir(o.out);
  const fs::path dir = o.out;
  write_file_atomic(dir / "activation_change.csv",
                    csv_with_provenance(activation_change_csv(a), {omp_get_max_threads()}));
  write_file_atomic(dir / "activation_change.svg",
                    activation_change_svg(a, e.model.physics.cell_radius, title));
  write_file_atomic(dir / "turn_correlation.csv",
                    csv_with_provenance(turn_correlation_csv(a), {omp_get_max_threads()}));
  write_file_atomic(dir / "turn_correlation.svg", turn_correlation_svg(a, o.window, title));
  write_file_atomic(dir / "product_correlation.csv",
                    csv_with_provenance(product_correlation_csv(a), {omp_get_max_threads()}));
  if (!a.products.empty()) {
    fmt::print(
        "diffusive products: Spearman correlation with the distance to the particle, mean over "
        "the turn's steps (negative: more nearer the food), and of left-minus-right with the "
        "place across the axis (positive: more on the food's side); inner: over the cells off "
        "the outline ({} of them)\n{:>12}  {:>10}  {:>10}  {:>10}  {:>10}  {:>6}  {:>10}\n",
        a.inner_cells, "product row", "left", "right", "inner left", "inner right", "side",
        "inner side");
    for (const ProductCorrelation& c : a.products)
      fmt::print("{:>12}  {:>10.2f}  {:>10.2f}  {:>10.2f}  {:>10.2f}  {:>6.2f}  {:>10.2f}\n", c.row,
                 c.all[0], c.all[1], c.inner[0], c.inner[1], c.side, c.side_inner);
  }
  fmt::print(
      "wrote activation_change.{{csv,svg}} (Fig 7), turn_correlation.{{csv,svg}} (Fig 8) and "
      "product_correlation.csv to {}\n",
      o.out);
}

}  // namespace

// CLI::Range lets NaN through (every comparison with it is false).
const CLI::Validator kFinite(
    [](std::string& text) {
      double v = 0;
      return CLI::detail::lexical_cast(text, v) && std::isfinite(v) ? std::string()
                                                                    : "not a finite number";
    },
    "FINITE");

void add_analyze_command(CLI::App& app) {
  auto o = std::make_shared<AnalyzeOptions>();
  CLI::App* cmd = app.add_subcommand(
      "analyze", "The paper's turning analyses (Figs 7 and 8) of a genome, as SVG and CSV");
  add_champion_options(*cmd, o->champion);
  cmd->add_option("--out", o->out, "folder for the SVG and CSV files")->required();
  cmd->add_option("--free-steps", o->turning.free_steps, "steps of swimming without food first")
      ->check(CLI::Range(1, 10000000));
  cmd->add_option("--average-steps", o->turning.average_steps,
                  "steps averaged with each food particle")
      ->check(CLI::Range(1, 10000000));
  cmd->add_option("--distance", o->turning.distance, "u, food distance from the centre of mass")
      ->check(kFinite & CLI::Range(0.0, 1e6));
  cmd->add_option("--angle", o->turning.angle_deg, "degrees left and right of the main axis")
      ->check(kFinite & CLI::Range(0.0, 180.0));
  cmd->add_option("--window", o->window, "steps of the turn drawn in turn_correlation.svg")
      ->check(CLI::Range(1, 10000000));
  cmd->callback([o] { run_analyze(*o); });
}

}  // namespace animat
