#include "engine/view/fitness_plot.h"

#include <algorithm>
#include <array>
#include <charconv>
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

}  // namespace

Chart fitness_chart(const fs::path& run_dir, const std::string& title) {
  std::error_code ec;
  if (!fs::is_directory(run_dir, ec))
    throw InputError(fmt::format("{}: no such run directory", run_dir.string()));
  const fs::path file = run_dir / "generations.csv";
  if (!fs::exists(file, ec))
    throw InputError(
        fmt::format("{}: missing (not a run directory of animat evolve?)", file.string()));
  const std::string text = read_file(file);
  const std::string name = file.string();

  Chart chart;
  chart.x.label = "generation";
  chart.y.label = "fitness";
  for (const char* s : {"best", "mean", "median"}) chart.series.push_back({.name = s});
  std::array<std::size_t, kColumns.size()> index{};
  std::size_t width = 0;
  std::string_view rest = text;
  for (int line_no = 1; !rest.empty(); ++line_no) {
    const std::size_t end = std::min(rest.find('\n'), rest.size());
    std::string_view line = rest.substr(0, end);
    rest.remove_prefix(std::min(end + 1, rest.size()));
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    const std::vector<Field> fields = split(line);
    if (line_no == 1) {
      for (std::size_t k = 0; k < kColumns.size(); ++k) {
        const auto found = std::find_if(fields.begin(), fields.end(),
                                        [&](const Field& f) { return f.text == kColumns[k]; });
        if (found == fields.end())
          throw InputError(
              fmt::format("{}:1:1: {}: no such column in the header", name, kColumns[k]));
        index[k] = found - fields.begin();
      }
      width = fields.size();
      continue;
    }
    if (fields.size() != width)
      throw InputError(fmt::format("{}:{}:1: {} fields where the header has {}", name, line_no,
                                   fields.size(), width));
    std::array<double, kColumns.size()> v{};
    for (std::size_t k = 0; k < kColumns.size(); ++k) {
      const Field& f = fields[index[k]];
      const auto [ptr, err] = std::from_chars(f.text.data(), f.text.data() + f.text.size(), v[k]);
      if (err != std::errc() || ptr != f.text.data() + f.text.size() || f.text.empty())
        throw InputError(fmt::format("{}:{}:{}: {}: not a number ('{}')", name, line_no, f.column,
                                     kColumns[k], f.text.substr(0, 40)));
    }
    for (std::size_t s = 0; s < chart.series.size(); ++s)
      chart.series[s].points.push_back(
          {v[0], v[s + 1],
           fmt::format("generation {:g}: {} {:.6g}", v[0], chart.series[s].name, v[s + 1])});
  }
  if (chart.series[0].points.empty()) throw InputError(fmt::format("{}: no generations yet", name));

  chart.title = title;
  if (chart.title.empty()) {
    const std::string experiment = experiment_name(run_dir);
    chart.title = fmt::format("fitness over generations, {}{}", run_dir.string(),
                              experiment.empty() ? "" : " (" + experiment + ")");
  }
  return chart;
}

std::string fitness_plot_svg(const fs::path& run_dir, const std::string& title) {
  return chart_svg(fitness_chart(run_dir, title));
}

}  // namespace animat
