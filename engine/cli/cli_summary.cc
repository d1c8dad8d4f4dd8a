#include "engine/cli/cli_summary.h"

#include <omp.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "base/atomic_file.h"
#include "base/input_error.h"
#include "base/number_text.h"
#include "base/provenance.h"
#include "engine/cli/cli_champion.h"
#include "engine/cli/cli_plugins.h"
#include "engine/evaluation/assay.h"

namespace animat {
namespace {

namespace fs = std::filesystem;

struct SummaryOptions {
  std::vector<std::string> inputs;
  AssayParams assay;
  std::string csv;
  int threads = 0;
};

// What a run directory says of itself: generations done, minutes spent, the threads of its
// last session (provenance.yaml), all absent for a genome file.
struct RunRecord {
  std::optional<int> generations;
  std::optional<double> minutes;
  std::optional<int> threads;
};

std::vector<std::string> split(std::string_view line) {
  std::vector<std::string> out;
  for (std::size_t start = 0;;) {
    const std::size_t comma = line.find(',', start);
    out.emplace_back(line.substr(start, comma - start));
    if (comma == std::string_view::npos) return out;
    start = comma + 1;
  }
}

// The whole of `text` as a number, else nothing (stoi would read "1e9" as 1).
template <typename T>
std::optional<T> whole(std::string_view text) {
  T v{};
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size() || text.empty()) return std::nullopt;
  return v;
}

RunRecord read_record(const fs::path& dir) {
  RunRecord r;
  std::error_code ec;
  if (fs::is_regular_file(fs::symlink_status(dir / "generations.csv", ec))) {
    const std::string csv = read_file(dir / "generations.csv");
    std::string_view rest = csv;
    std::vector<std::string> names;
    double seconds = 0;
    bool timed = true;  // every row has its seconds: else the minutes are unknown
    int last = -1;
    while (!rest.empty()) {
      const std::size_t end = std::min(rest.find('\n'), rest.size());
      const std::string_view line = rest.substr(0, end);
      rest.remove_prefix(std::min(end + 1, rest.size()));
      if (line.empty() || line[0] == '#') continue;
      const std::vector<std::string> f = split(line);
      if (names.empty()) {
        names = f;
        timed = std::find(names.begin(), names.end(), "seconds") != names.end();
        continue;
      }
      for (std::size_t k = 0; k < names.size(); ++k) {
        const std::string_view v = k < f.size() ? std::string_view(f[k]) : std::string_view();
        if (names[k] == "generation") last = whole<int>(v).value_or(last);
        const std::optional<double> s = names[k] == "seconds" ? whole<double>(v) : std::nullopt;
        if (names[k] == "seconds") timed = timed && s && *s >= 0, seconds += s.value_or(0);
      }
    }
    if (last >= 0) r.generations = last;
    if (last >= 0 && timed) r.minutes = seconds / 60.0;
  }
  if (fs::is_regular_file(fs::symlink_status(dir / "provenance.yaml", ec))) {
    const std::string p = read_file(dir / "provenance.yaml", kMaxProvenanceBytes);
    const std::size_t at = p.rfind("\n    threads: ");
    if (at != std::string::npos) {
      const std::size_t from = at + 14, to = std::min(p.find('\n', from), p.size());
      r.threads = whole<int>(std::string_view(p).substr(from, to - from));
    }
  }
  return r;
}

struct Row {
  std::string name;
  std::string seed;
  RunRecord record;
  Assay a;
};

// A number of the table with its decimals in Markdown; in the CSV at full precision. Not
// finite: empty.
using Num = std::function<std::string(double v, int decimals)>;

std::string markdown_number(double v, int decimals) {
  return std::isfinite(v) ? display_number(v, decimals) : "";
}

std::string csv_value(double v, int) {
  return std::isfinite(v) ? csv_number(v) : "";
}

// The columns, each a header and its Markdown and CSV text.
struct Column {
  const char* markdown;
  std::vector<const char*> csv;  // one CSV column per value
  std::function<std::vector<std::string>(const Row&, const Num&)> values;
  // The Markdown cell of several values (unset: joined by " / ").
  std::function<std::string(const std::vector<std::string>&)> cell = nullptr;
};

std::vector<Column> columns() {
  const auto side = [](const Row& r, int s) -> const AssaySide& { return r.a.sides[s]; };
  const auto lengths = [](const Row& r, double u) {
    return r.a.body_length > 0 ? u / r.a.body_length : NAN;
  };
  return {
      {"run", {"run"}, [](const Row& r, const Num&) { return std::vector<std::string>{r.name}; }},
      {"seed", {"seed"}, [](const Row& r, const Num&) { return std::vector<std::string>{r.seed}; }},
      {"generations",
       {"generations"},
       [](const Row& r, const Num&) {
         return std::vector<std::string>{
             r.record.generations ? std::to_string(*r.record.generations) : ""};
       }},
      {"minutes (threads)",
       {"minutes", "threads"},
       [](const Row& r, const Num& num) {
         return std::vector<std::string>{r.record.minutes ? num(*r.record.minutes, 1) : "",
                                         r.record.threads ? std::to_string(*r.record.threads) : ""};
       },
       [](const std::vector<std::string>& v) {
         const auto known = [](const std::string& x) { return x.empty() ? "unknown" : x; };
         return fmt::format("{} ({})", known(v[0]), known(v[1]));
       }},
      {"fitness",
       {"fitness"},
       [](const Row& r, const Num& num) {
         return std::vector<std::string>{r.a.evaluation.viable ? num(r.a.evaluation.fitness, 3)
                                                               : ""};
       }},
      {"test-1 `d` / body length (u)",
       {"displacement", "body_length"},
       [](const Row& r, const Num& num) {
         return std::vector<std::string>{num(r.a.evaluation.displacement, 0),
                                         num(r.a.body_length, 0)};
       }},
      {"shape: cells, chambers, along / across (u)",
       {"shape", "cells", "chambers", "along", "across"},
       [](const Row& r, const Num& num) {
         if (!r.a.evaluation.viable) return std::vector<std::string>(5);
         const BodyShape& b = r.a.shape;
         return std::vector<std::string>{std::string(shape_class_name(b.kind)),
                                         std::to_string(b.cells), std::to_string(b.chambers),
                                         num(b.along, 0), num(b.across, 0)};
       },
       [](const std::vector<std::string>& v) {
         return fmt::format("{} {}, {}, {} / {}", v[0], v[1], v[2], v[3], v[4]);
       }},
      {"swims",
       {"swims"},
       [](const Row& r, const Num&) { return std::vector<std::string>{r.a.swims ? "yes" : "no"}; }},
      {"reached left, signal / blind",
       {"reach_left_signal", "reach_left_blind"},
       [=](const Row& r, const Num& num) {
         return std::vector<std::string>{num(side(r, 0).reach_signal, 2),
                                         num(side(r, 0).reach_blind, 2)};
       }},
      {"reached right",
       {"reach_right_signal", "reach_right_blind"},
       [=](const Row& r, const Num& num) {
         return std::vector<std::string>{num(side(r, 1).reach_signal, 2),
                                         num(side(r, 1).reach_blind, 2)};
       }},
      {"final distance with the signal, left / right (u)",
       {"final_left_signal", "final_right_signal"},
       [=](const Row& r, const Num& num) {
         return std::vector<std::string>{num(side(r, 0).final_signal, 0),
                                         num(side(r, 1).final_signal, 0)};
       }},
      {"closed with the signal, left / right",
       {"closed_left_signal", "closed_right_signal"},
       [=](const Row& r, const Num& num) {
         return std::vector<std::string>{num(side(r, 0).closed_signal, 2),
                                         num(side(r, 1).closed_signal, 2)};
       }},
      {"median travel to the food, left / right (body lengths)",
       {"travel_left_lengths", "travel_right_lengths"},
       [=](const Row& r, const Num& num) {
         return std::vector<std::string>{num(lengths(r, side(r, 0).travel_reached), 1),
                                         num(lengths(r, side(r, 1).travel_reached), 1)};
       }},
      {"turn with the signal / blind, left (deg)",
       {"turn_left_signal", "turn_left_blind"},
       [=](const Row& r, const Num& num) {
         return std::vector<std::string>{num(side(r, 0).turn_signal, 0),
                                         num(side(r, 0).turn_blind, 0)};
       }},
      {"right",
       {"turn_right_signal", "turn_right_blind"},
       [=](const Row& r, const Num& num) {
         return std::vector<std::string>{num(side(r, 1).turn_signal, 0),
                                         num(side(r, 1).turn_blind, 0)};
       }},
      {"foraging, signal / blind",
       {"forage_signal", "forage_blind"},
       [](const Row& r, const Num&) {
         return std::vector<std::string>{std::to_string(r.a.forage_signal),
                                         std::to_string(r.a.forage_blind)};
       }},
      {"verdict",
       {"verdict"},
       [](const Row& r, const Num&) { return std::vector<std::string>{r.a.verdict}; }},
      {"behaviour class",
       {"behaviour"},
       [](const Row& r, const Num&) {
         const BehaviourClass& b = r.a.behaviour;
         return std::vector<std::string>{b.detail.empty() ? b.name : b.name + ", " + b.detail};
       }},
  };
}

std::string csv_field(const std::string& v) {
  if (v.find_first_of(",\"\n\r") == std::string::npos) return v;
  std::string q = "\"";
  for (const char c : v) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

// A cell's text that cannot end its cell or row: a run may be named "a|b", or hold a newline.
std::string markdown_cell(const std::string& v) {
  std::string out;
  for (std::size_t k = 0; k < v.size(); ++k) {
    if (v[k] == '\\' || v[k] == '|') out += '\\';
    if (v[k] == '\r' && k + 1 < v.size() && v[k + 1] == '\n') continue;
    out += v[k] == '\n' || v[k] == '\r' ? std::string("<br>") : std::string(1, v[k]);
  }
  return out;
}

std::string markdown(const std::vector<Row>& rows) {
  const std::vector<Column> cols = columns();
  std::vector<std::string> head, rule;
  for (const Column& c : cols) head.push_back(c.markdown), rule.push_back("---");
  std::string out = fmt::format("| {} |\n|{}|\n", fmt::join(head, " | "), fmt::join(rule, "|"));
  for (const Row& r : rows) {
    std::vector<std::string> cells;
    for (const Column& c : cols) {
      std::vector<std::string> v = c.values(r, markdown_number);
      for (std::string& x : v) x = markdown_cell(x);
      const bool none =
          std::all_of(v.begin(), v.end(), [](const std::string& x) { return x.empty(); });
      if (none)
        cells.emplace_back();
      else if (v.size() == 1)
        cells.push_back(v[0]);
      else if (c.cell)
        cells.push_back(c.cell(v));
      else
        cells.push_back(fmt::format("{}", fmt::join(v, " / ")));
    }
    if (r.a.chemotactic) cells[cells.size() - 2] = "**" + cells[cells.size() - 2] + "**";
    out += fmt::format("| {} |\n", fmt::join(cells, " | "));
  }
  return out;
}

std::string csv(const std::vector<Row>& rows) {
  const std::vector<Column> cols = columns();
  std::vector<std::string> head;
  for (const Column& c : cols)
    for (const char* h : c.csv) head.push_back(h);
  std::string out = fmt::format("{}\n", fmt::join(head, ","));
  for (const Row& r : rows) {
    std::vector<std::string> cells;
    for (const Column& c : cols)
      for (const std::string& v : c.values(r, csv_value)) cells.push_back(csv_field(v));
    out += fmt::format("{}\n", fmt::join(cells, ","));
  }
  return out;
}

void run_summary(const SummaryOptions& o) {
  check_output_file(o.csv);
  if (o.threads > 0) omp_set_num_threads(o.threads);
  // Every input is read before anything runs, so a bad one stops the command at once.
  std::vector<Row> rows;
  std::vector<Champion> champions;
  for (const std::string& in : o.inputs) {
    std::error_code ec;
    const bool run_dir = fs::is_directory(in, ec);
    ChampionOptions c;
    c.genome = run_dir ? (fs::path(in) / "champion.yaml").string() : in;
    if (!fs::exists(c.genome, ec))
      throw InputError(fmt::format("{}: no such {}", c.genome, run_dir ? "champion" : "file"));
    champions.push_back(load_champion(c));
    Row r;
    r.name = run_dir ? fs::path(in).lexically_normal().filename().string()
                     : fs::path(in).stem().string();
    if (r.name.empty()) r.name = in;
    r.seed = std::to_string(champions.back().run_seed.value_or(champions.back().experiment.seed));
    if (run_dir) r.record = read_record(in);
    rows.push_back(std::move(r));
  }
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const Champion& c = champions[k];
    rows[k].a =
        run_assay(c.genome, c.experiment, champion_components(c.experiment), c.eval_seed, o.assay);
  }
  fmt::print("{}", markdown(rows));
  int chemotactic = 0, lines = 0, turners_of_lines = 0;
  for (const Row& r : rows) {
    chemotactic += r.a.chemotactic;
    const bool line = r.a.evaluation.viable && r.a.shape.kind == ShapeClass::kLine;
    lines += line;
    turners_of_lines += line && r.a.chemotactic;
  }
  fmt::print("\nchemotactic: {} of {}\n", chemotactic, rows.size());
  fmt::print("lines: {} of {} ({} of them chemotactic)\n", lines, rows.size(), turners_of_lines);
  if (!o.csv.empty()) {
    write_file_atomic(
        o.csv,
        csv_with_provenance(csv(rows), {omp_get_max_threads(), 0,
                                        champions.front().experiment.model.physics.batch_lanes}));
    fmt::print("wrote {} ({} rows)\n", o.csv, rows.size());
  }
}

}  // namespace

void add_summary_command(CLI::App& app) {
  auto o = std::make_shared<SummaryOptions>();
  CLI::App* cmd = app.add_subcommand(
      "summary",
      "Assay the champion of each run directory (or genome file) and print one table: seed, "
      "generations, minutes, fitness, reach rates, verdict, behaviour class");
  cmd->add_option("runs", o->inputs, "run directories of animat evolve, or genome files")
      ->required();
  cmd->add_option("--csv", o->csv, "write the table as CSV here (replaced atomically)");
  cmd->add_option("--placements", o->assay.placements,
                  "held-out placements of each assay, half left and half right (default 40)")
      ->check(CLI::Range(2, 100000));
  cmd->add_option("--seed", o->assay.seed, "seed of the assays' placements (default 1)");
  cmd->add_option("--threads", o->threads, "worker threads (default: all cores)")
      ->check(CLI::Range(1, 4096));
  add_allow_plugin_dirs_flag(*cmd);
  cmd->callback([o] {
    if (o->assay.placements % 2)
      throw CLI::ValidationError("--placements", "must be even: half left, half right");
    run_summary(*o);
  });
}

}  // namespace animat
