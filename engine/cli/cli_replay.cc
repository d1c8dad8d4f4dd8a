#include "engine/cli/cli_replay.h"

#include <filesystem>
#include <memory>
#include <system_error>

#include <fmt/format.h>

#include "base/atomic_file.h"
#include "base/input_error.h"
#include "engine/cli/cli_champion.h"
#include "engine/cli/cli_numbers.h"
#include "engine/evaluation/command_options.h"
#include "engine/view/body_svg.h"
#include "engine/view/replay_html.h"

namespace animat {
namespace {

namespace fs = std::filesystem;

struct ReplayOptions {
  ChampionOptions champion;
  std::string html;
  std::vector<int> svg_frames;
  std::string out;
  std::string phase = "test 1";
  std::optional<int> stride;
};

// Frame f of a phase as a figure-style picture: activation colours, food, trail, step label.
BodyPicture frame_picture(const Replay& r, const ReplayPhase& p, int f) {
  BodyPicture b;
  const int first = p.first[f], n = p.cells[f];
  b.x = std::span<const float>(p.x).subspan(first, n);
  b.y = std::span<const float>(p.y).subspan(first, n);
  b.topology = &p.topologies[p.topology[f]];
  for (int i = 0; i < n; ++i) b.fill.push_back(activation_color(p.activation[first + i]));
  b.cell_radius = r.cell_radius;
  b.food = p.food;
  b.food_radius = r.food_radius;
  for (int g = 0; g <= f; ++g) {
    double cx = 0, cy = 0;
    for (int i = 0; i < p.cells[g]; ++i) cx += p.x[p.first[g] + i], cy += p.y[p.first[g] + i];
    b.trail.emplace_back(cx / p.cells[g], cy / p.cells[g]);
  }
  b.label = fmt::format("{}, step {}", p.name, p.step[f]);
  return b;
}

// The file name stem of a phase's frames: "test 1" -> test_1.
std::string frame_stem(std::string phase) {
  std::ranges::replace(phase, ' ', '_');
  return phase;
}

void write_svg_frames(const Replay& r, const ReplayOptions& o) {
  const auto phase = std::ranges::find(r.phases, o.phase, &ReplayPhase::name);
  if (phase == r.phases.end()) {
    std::vector<std::string> names;
    for (const ReplayPhase& p : r.phases) names.push_back(p.name);
    throw InputError(fmt::format("--phase: '{}' was not simulated (phases: {})", o.phase,
                                 fmt::join(names, ", ")));
  }
  std::vector<BodyPicture> pictures;
  for (const int step : o.svg_frames) {
    const auto at = std::ranges::find(phase->step, step);
    if (at == phase->step.end())
      throw InputError(fmt::format("--svg-frames: step {} is not in {} (steps 0 to {}, every {})",
                                   step, phase->name, phase->step.back(), r.stride));
    pictures.push_back(frame_picture(r, *phase, static_cast<int>(at - phase->step.begin())));
  }
  create_output_dir(o.out);
  const std::string stem = frame_stem(o.phase);
  for (std::size_t k = 0; k < pictures.size(); ++k)
    write_file_atomic(fs::path(o.out) / fmt::format("{}_step_{}.svg", stem, o.svg_frames[k]),
                      body_svg(std::span(&pictures[k], 1)));
  write_file_atomic(fs::path(o.out) / fmt::format("{}_strip.svg", stem),
                    body_svg(pictures, 240, 240, fmt::format("{}: {}", r.title, phase->name)));
  fmt::print("wrote {} SVG frames of {} and {}_strip.svg to {}\n", pictures.size(), phase->name,
             stem, o.out);
}

void run_replay(const ReplayOptions& o) {
  if (o.html.empty() && o.svg_frames.empty())
    throw InputError("replay: nothing to write: give --html OUT or --svg-frames STEPS --out DIR");
  if (!o.svg_frames.empty() && o.out.empty())
    throw InputError("replay: --svg-frames needs --out DIR");
  check_output_file(o.html);
  check_output_dir(o.out);
  // Every frame file is checked before the replay is simulated.
  for (const int step : o.svg_frames)
    check_output_files(o.out, {fmt::format("{}_step_{}.svg", frame_stem(o.phase), step)});
  if (!o.svg_frames.empty())
    check_output_files(o.out, {fmt::format("{}_strip.svg", frame_stem(o.phase))});
  if (!o.html.empty() && !o.out.empty() &&
      fs::weakly_canonical(o.html) == fs::weakly_canonical(o.out))
    throw InputError(
        fmt::format("--html {} and --out {}: one path for a file and a folder", o.html, o.out));
  const Champion c = load_champion(o.champion);
  // SVG snapshots are of exact steps: record every step unless told otherwise.
  const int stride = o.stride.value_or(o.svg_frames.empty() ? 10 : 1);
  Replay r =
      record_replay(c.genome, c.experiment, champion_components(c.experiment), c.eval_seed, stride);
  r.title = fmt::format("{} under {}", o.champion.genome, c.experiment.name);
  r.recorded_fitness = c.recorded_fitness;
  const Evaluation& ev = r.evaluation;
  fmt::print("{}: {}", r.title,
             ev.viable ? fmt::format("fitness {:.6g}", ev.fitness) : "not viable: " + ev.reason);
  if (c.recorded_fitness)
    fmt::print(" ({})", recorded_fitness_note(*c.recorded_fitness, ev.fitness));
  fmt::print("\n");
  if (!o.svg_frames.empty()) write_svg_frames(r, o);
  if (!o.html.empty()) {
    const std::string page = replay_html(r);
    write_file_atomic(o.html, page);
    int frames = 0;
    for (const ReplayPhase& p : r.phases) frames += p.frames();
    fmt::print("wrote {} ({:.1f} MB, {} phases, {} frames, a frame every {} steps)\n", o.html,
               page.size() / 1e6, r.phases.size(), frames, r.stride);
  }
}

}  // namespace

void add_replay_command(CLI::App& app) {
  auto o = std::make_shared<ReplayOptions>();
  CLI::App* cmd = app.add_subcommand(
      "replay",
      "Re-simulate a genome (development and tests 1-5) and write an HTML viewer or SVG frames");
  add_champion_options(*cmd, o->champion);
  cmd->add_option("--html", o->html, "write a self-contained HTML viewer here");
  cmd->add_option("--svg-frames", o->svg_frames, "steps to draw as SVG, e.g. 0,20,40")
      ->delimiter(',');
  cmd->add_option("--out", o->out, "folder for the SVG frames");
  cmd->add_option("--phase", o->phase, "phase of the SVG frames: development, test 1 ... test 5");
  cmd->add_option(flag_name(options::kStride), o->stride,
                  "record a frame every N steps (default 10 for HTML, 1 with --svg-frames)")
      ->transform(option_check(options::kStride));
  cmd->callback([o] { run_replay(*o); });
}

}  // namespace animat
