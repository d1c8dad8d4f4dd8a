#include "engine/studies/robustness.h"

#include <algorithm>
#include <charconv>
#include <cmath>

#include <fmt/format.h>

#include "base/input_error.h"
#include "base/statistics.h"
#include "engine/evaluation/command_options.h"
#include "engine/view/svg_chart.h"

namespace animat {
namespace {

Experiment at_level(const Experiment& e, const RobustnessParams& r, const std::string& value,
                    std::uint64_t seed) {
  Experiment x = e;
  apply_overrides(x, {r.key + "=" + value, fmt::format("perturbation.seed={}", seed)}, r.option);
  return x;
}

double as_number(const std::string& v) {
  if (v == "true") return 1.0;
  if (v == "false") return 0.0;
  double d = 0.0;
  const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), d);
  return ec == std::errc() && end == v.data() + v.size() ? d : NAN;
}

// Over the finite values (all NaN: NaN).
Spread spread(const std::vector<double>& v) {
  std::vector<double> f;
  for (const double x : v)
    if (std::isfinite(x)) f.push_back(x);
  if (f.empty()) return {NAN, NAN, NAN};
  const auto [lo, hi] = std::minmax_element(f.begin(), f.end());
  return {mean(f), *lo, *hi};
}

}  // namespace

RobustnessParams parse_sweep(std::string_view sweep, int draws, std::string_view option) {
  RobustnessParams r;
  r.draws = draws;
  r.option = option;
  const std::size_t eq = sweep.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == sweep.size())
    throw InputError(fmt::format("{} {}: expected KEY=V1,V2,...", option, sweep));
  r.key = sweep.substr(0, eq);
  for (std::size_t at = eq + 1; at <= sweep.size();) {
    const std::size_t comma = std::min(sweep.find(',', at), sweep.size());
    if (comma == at) throw InputError(fmt::format("{} {}: an empty value", option, sweep));
    r.values.emplace_back(sweep.substr(at, comma - at));
    at = comma + 1;
  }
  return r;
}

void check_robustness_params(const Experiment& e, const RobustnessParams& r) {
  if (r.key == "perturbation.seed")
    throw InputError(fmt::format(
        "{} perturbation.seed: the draws set it (each draw is perturbation.seed + its index); "
        "sweep a perturbation's size",
        r.option));
  if (r.values.empty()) throw InputError(fmt::format("{} {}: no values", r.option, r.key));
  if (r.draws < options::kDraws.min || r.draws > options::kDraws.max)
    throw InputError(fmt::format("draws {}: expected {} to {}", r.draws, options::kDraws.min,
                                 options::kDraws.max));
  for (const std::string& v : r.values) {
    // The first and the last draw's seed, so a seed past the key's range is caught here.
    (void)at_level(e, r, v, e.model.perturbation.seed);
    (void)at_level(e, r, v, std::uint64_t(e.model.perturbation.seed) + r.draws - 1);
    if (std::isnan(as_number(v)))
      throw InputError(
          fmt::format("{} {}={}: a size is a number (or true/false)", r.option, r.key, v));
  }
}

Robustness run_robustness(const Genome& genome, const Experiment& e, const Components& c,
                          std::uint64_t eval_seed, const AssayParams& a,
                          const RobustnessParams& r) {
  check_robustness_params(e, r);
  Robustness out;
  out.key = r.key;
  out.first_seed = static_cast<std::uint64_t>(e.model.perturbation.seed);
  out.draws = r.draws;
  for (const std::string& v : r.values) {
    RobustnessLevel level;
    level.value = v;
    level.size = as_number(v);
    for (int d = 0; d < r.draws; ++d) {
      const Experiment x = at_level(e, r, v, out.first_seed + d);
      const Assay s = run_assay(genome, x, c, eval_seed, a);
      const auto both = [&](double AssaySide::*m) { return 0.5 * (s.sides[0].*m + s.sides[1].*m); };
      // A damaged body that fails the viability checks (e.g. comes apart) reaches no food
      // and has no turn.
      const bool ran = !s.placements.empty();
      level.not_viable += !s.evaluation.viable;
      level.reach_signal.push_back(ran ? both(&AssaySide::reach_signal) : 0.0);
      level.reach_blind.push_back(ran ? both(&AssaySide::reach_blind) : 0.0);
      level.turn_signal.push_back(ran ? both(&AssaySide::turn_signal) : NAN);
      level.chemotactic += s.chemotactic;
      level.swims += s.swims;
    }
    level.signal = spread(level.reach_signal);
    level.blind = spread(level.reach_blind);
    level.turn = spread(level.turn_signal);
    out.levels.push_back(std::move(level));
  }
  return out;
}

std::string robustness_table(const Robustness& r) {
  std::string out = fmt::format(
      "{}: {} draws per size (perturbation.seed {} to {}); mean [smallest, largest] over the "
      "draws, both sides\n",
      r.key, r.draws, r.first_seed, r.first_seed + r.draws - 1);
  out += fmt::format("{:>10}  {:>22}  {:>22}  {:>26}  {:>11}  {:>5}  {:>10}\n", "size",
                     "reach with signal", "reach blind", "turn with signal (deg)", "chemotactic",
                     "swims", "not viable");
  const auto cell = [](const Spread& s, const char* f) {
    return fmt::format("{} [{}, {}]", fmt::format(fmt::runtime(f), s.mean),
                       fmt::format(fmt::runtime(f), s.lo), fmt::format(fmt::runtime(f), s.hi));
  };
  for (const RobustnessLevel& l : r.levels)
    out += fmt::format("{:>10}  {:>22}  {:>22}  {:>26}  {:>7}/{:<3}  {:>3}/{:<1}  {:>8}/{}\n",
                       l.value, cell(l.signal, "{:.2f}"), cell(l.blind, "{:.2f}"),
                       std::isnan(l.turn.mean) ? "-" : cell(l.turn, "{:.1f}"), l.chemotactic,
                       r.draws, l.swims, r.draws, l.not_viable, r.draws);
  return out;
}

std::string robustness_csv(const Robustness& r) {
  std::string out = "key,size,draw,perturbation_seed,reach_signal,reach_blind,turn_signal_deg\n";
  for (const RobustnessLevel& l : r.levels)
    for (std::size_t d = 0; d < l.reach_signal.size(); ++d)
      out += fmt::format("{},{},{},{},{:.17g},{:.17g},{:.17g}\n", r.key, l.value, d,
                         r.first_seed + d, l.reach_signal[d], l.reach_blind[d], l.turn_signal[d]);
  return out;
}

std::string robustness_svg(const Robustness& r, const std::string& title) {
  const auto series = [&](const char* name, const char* color, Spread RobustnessLevel::*m) {
    ChartSeries s{name, color};
    s.markers = true;
    for (const RobustnessLevel& l : r.levels) {
      const Spread& v = l.*m;
      s.points.push_back(
          {l.size, v.mean,
           fmt::format("{} = {}: {:.3g} ({:.3g}-{:.3g})", r.key, l.value, v.mean, v.lo, v.hi)});
      s.band_lo.push_back(v.lo);
      s.band_hi.push_back(v.hi);
    }
    return s;
  };
  Chart reach;
  reach.title = title;
  reach.x.label = r.key;
  reach.y.label = "reach rate (both sides)";
  reach.width = 520;
  reach.height = 400;
  reach.series = {series("with the signal", "#1f77b4", &RobustnessLevel::signal),
                  series("blind", "#888888", &RobustnessLevel::blind)};
  reach.references = {{0.0, false, "", "#bbb"}};
  Chart turn = reach;
  turn.title = fmt::format("turn toward the food with the signal, {} draws per size", r.draws);
  turn.y.label = "degrees";
  turn.series = {series("turn with the signal", "#d62728", &RobustnessLevel::turn)};
  return fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{}\" height=\"{}\">\n{}<g "
      "transform=\"translate({},0)\">\n{}</g>\n</svg>\n",
      reach.width + turn.width, reach.height, chart_svg(reach), reach.width, chart_svg(turn));
}

}  // namespace animat
