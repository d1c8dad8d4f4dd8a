#include "engine/evolution/run_jsonl.h"

#include <cmath>

#include <fmt/format.h>

#include "base/provenance.h"

namespace animat {

std::string json_string(std::string_view text) {
  std::string out(1, '"');
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\')
      out += fmt::format("\\{}", c);
    else if (c == '\n')
      out += "\\n";
    else if (u < 0x20 || u == 0x7f)
      out += fmt::format("\\u{:04x}", u);
    else
      out += c;  // UTF-8 passes as it is
  }
  out += '"';
  return out;
}

JsonLine::JsonLine(std::string_view event) {
  text_ = fmt::format("{{\"event\":{},\"time\":{}", json_string(event), json_string(utc_now()));
}

void JsonLine::key(std::string_view k) {
  text_ += fmt::format(",{}:", json_string(k));
}

JsonLine& JsonLine::add(std::string_view k, std::string_view text) {
  key(k);
  text_ += json_string(text);
  return *this;
}

JsonLine& JsonLine::add(std::string_view k, double v) {
  key(k);
  // The shortest text that reads back as the same double.
  text_ += std::isfinite(v) ? fmt::format("{}", v) : "null";
  return *this;
}

JsonLine& JsonLine::add(std::string_view k, long long v) {
  key(k);
  text_ += std::to_string(v);
  return *this;
}

JsonLine generation_event(const GenerationStats& g) {
  JsonLine j("generation");
  j.add("generation", g.generation)
      .add("best_fitness", g.best)
      .add("mean_fitness", g.mean)
      .add("median_fitness", g.median)
      .add("std_fitness", g.stddev)
      .add("min_fitness", g.min)
      .add("best_so_far", g.best_so_far)
      .add("viable_fraction", g.viable_fraction)
      .add("mean_genome_size", g.mean_genome_size)
      .add("mean_cells", g.mean_cells)
      .add("evaluations", g.evaluations)
      .add("seconds", g.seconds);
  return j;
}

}  // namespace animat
