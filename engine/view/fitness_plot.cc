#include "engine/view/fitness_plot.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <limits>
#include <string_view>
#include <vector>

#include <fmt/format.h>

#include "base/atomic_file.h"
#include "base/input_error.h"
#include "engine/config/experiment.h"

namespace animat {
namespace {

namespace fs = std::filesystem;

constexpr std::array<std::string_view, 4> kColumns{"generation", "best_fitness", "mean_fitness",
                                                   "median_fitness"};
// Newer columns: read where the header has them (empty fields are NaN).
constexpr std::array<std::string_view, 2> kOptional{"std_fitness", "best_so_far"};

struct Field {
  std::string_view text;
  int column;  // 1-based character column where the field starts
};

std::vector<Field> split(std::string_view line) {
  std::vector<Field> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = std::min(line.find(',', start), line.size());
    std::string_view f = line.substr(start, comma - start);
    int column = static_cast<int>(start) + 1;
    while (!f.empty() && f.front() == ' ') f.remove_prefix(1), ++column;
    while (!f.empty() && f.back() == ' ') f.remove_suffix(1);
    fields.push_back({f, column});
    if (comma == line.size()) return fields;
    start = comma + 1;
  }
}

// The experiment's name, or nothing: a damaged experiment.yaml must not stop the plot.
std::string experiment_name(const fs::path& run_dir) {
  try {
    return read_experiment_file(run_dir / "experiment.yaml").name;
  } catch (const std::exception&) {
    return "";
  }
}

// The columns of one run's generations.csv.
struct Generations {
  std::vector<double> generation, best, mean, median, stddev, best_so_far;
};

Generations read_generations(const fs::path& run_dir) {
  std::error_code ec;
  if (!fs::is_directory(run_dir, ec))
    throw InputError(fmt::format("{}: no such run directory", run_dir.string()));
  const fs::path file = run_dir / "generations.csv";
  if (!fs::exists(file, ec))
    throw InputError(
        fmt::format("{}: missing (not a run directory of animat evolve?)", file.string()));
  const std::string text = read_file(file);
  const std::string name = file.string();
  Generations g;
  std::array<std::vector<double>*, kColumns.size() + kOptional.size()> out{
      &g.generation, &g.best, &g.mean, &g.median, &g.stddev, &g.best_so_far};
  std::array<std::ptrdiff_t, kColumns.size() + kOptional.size()> index{};
  std::size_t width = 0;
  std::string_view rest = text;
  for (int line_no = 1; !rest.empty(); ++line_no) {
    const std::size_t end = std::min(rest.find('\n'), rest.size());
    std::string_view line = rest.substr(0, end);
    rest.remove_prefix(std::min(end + 1, rest.size()));
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    const std::vector<Field> fields = split(line);
    if (line_no == 1) {
      for (std::size_t k = 0; k < index.size(); ++k) {
        const std::string_view column =
            k < kColumns.size() ? kColumns[k] : kOptional[k - kColumns.size()];
        const auto found = std::find_if(fields.begin(), fields.end(),
                                        [&](const Field& f) { return f.text == column; });
        if (found == fields.end() && k < kColumns.size())
          throw InputError(fmt::format("{}:1:1: {}: no such column in the header", name, column));
        index[k] = found == fields.end() ? -1 : found - fields.begin();
      }
      width = fields.size();
      continue;
    }
    if (fields.size() != width)
      throw InputError(fmt::format("{}:{}:1: {} fields where the header has {}", name, line_no,
                                   fields.size(), width));
    for (std::size_t k = 0; k < index.size(); ++k) {
      double v = std::numeric_limits<double>::quiet_NaN();
      if (index[k] >= 0) {
        const Field& f = fields[index[k]];
        const bool optional = k >= kColumns.size();
        if (!(optional && f.text.empty())) {
          const auto [ptr, err] = std::from_chars(f.text.data(), f.text.data() + f.text.size(), v);
          if (err != std::errc() || ptr != f.text.data() + f.text.size() || f.text.empty())
            throw InputError(fmt::format(
                "{}:{}:{}: {}: not a number ('{}')", name, line_no, f.column,
                optional ? kOptional[k - kColumns.size()] : kColumns[k], f.text.substr(0, 40)));
        }
      }
      out[k]->push_back(v);
    }
  }
  if (g.generation.empty()) throw InputError(fmt::format("{}: no generations yet", name));
  // best_so_far of files without it (or with gaps): the running maximum of best_fitness.
  double so_far = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < g.best.size(); ++i) {
    so_far = std::max(so_far, g.best[i]);
    if (std::isnan(g.best_so_far[i])) g.best_so_far[i] = so_far;
  }
  return g;
}

ChartSeries series(std::string name, const std::vector<double>& x, const std::vector<double>& y) {
  ChartSeries s{.name = std::move(name)};
  for (std::size_t i = 0; i < x.size(); ++i)
    s.points.push_back({x[i], y[i], fmt::format("generation {:g}: {} {:.6g}", x[i], s.name, y[i])});
  return s;
}

std::string run_label(const fs::path& dir) {
  const fs::path p = dir.lexically_normal();
  const std::string leaf = (p.has_filename() ? p : p.parent_path()).filename().string();
  return leaf.empty() ? dir.string() : leaf;
}

}  // namespace

Chart fitness_chart(const fs::path& run_dir, const std::string& title) {
  const Generations g = read_generations(run_dir);
  Chart chart;
  chart.x.label = "generation";
  chart.y.label = "fitness";
  chart.series.push_back(series("best so far", g.generation, g.best_so_far));
  ChartSeries best = series("best", g.generation, g.best);
  best.line = false;  // each generation's own best: points, since it may fall from one to the next
  best.markers = true;
  chart.series.push_back(std::move(best));
  ChartSeries mean = series("mean", g.generation, g.mean);
  if (std::any_of(g.stddev.begin(), g.stddev.end(), [](double v) { return !std::isnan(v); })) {
    mean.name = "mean ± sd";
    for (std::size_t i = 0; i < g.mean.size(); ++i) {
      mean.band_lo.push_back(g.mean[i] - g.stddev[i]);
      mean.band_hi.push_back(g.mean[i] + g.stddev[i]);
    }
  }
  chart.series.push_back(std::move(mean));
  chart.series.push_back(series("median", g.generation, g.median));
  chart.title = title;
  if (chart.title.empty()) {
    const std::string experiment = experiment_name(run_dir);
    chart.title = fmt::format("fitness over generations, {}{}", run_dir.string(),
                              experiment.empty() ? "" : " (" + experiment + ")");
  }
  return chart;
}

Chart fitness_chart(const std::vector<fs::path>& run_dirs, const std::string& title) {
  if (run_dirs.size() == 1) return fitness_chart(run_dirs[0], title);
  Chart chart;
  chart.x.label = "generation";
  chart.y.label = "best fitness so far";
  std::vector<Generations> runs;
  for (const fs::path& d : run_dirs) runs.push_back(read_generations(d));
  // Across runs, at each generation every run has reached: the median and the range.
  std::size_t common = runs[0].generation.size();
  for (const Generations& r : runs) common = std::min(common, r.generation.size());
  ChartSeries median{.name = "median, band: min to max", .color = "#222"};
  for (std::size_t i = 0; i < common; ++i) {
    std::vector<double> v;
    for (const Generations& r : runs) v.push_back(r.best_so_far[i]);
    std::sort(v.begin(), v.end());
    const double m = v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
    median.points.push_back(
        {runs[0].generation[i], m,
         fmt::format("generation {:g}: median {:.6g}", runs[0].generation[i], m)});
    median.band_lo.push_back(v.front());
    median.band_hi.push_back(v.back());
  }
  for (std::size_t k = 0; k < runs.size(); ++k)
    chart.series.push_back(series(run_label(run_dirs[k]), runs[k].generation, runs[k].best_so_far));
  chart.series.push_back(std::move(median));
  chart.title = title.empty() ? fmt::format("best fitness so far, {} runs", runs.size()) : title;
  return chart;
}

std::string fitness_plot_svg(const std::vector<fs::path>& run_dirs, const std::string& title) {
  return chart_svg(fitness_chart(run_dirs, title));
}

}  // namespace animat
