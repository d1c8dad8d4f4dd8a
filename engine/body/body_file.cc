#include "engine/body/body_file.h"

#include <fmt/format.h>

#include "base/atomic_file.h"
#include "base/yaml_reader.h"

namespace animat {

std::string body_to_yaml(const BodyState& body) {
  std::string out =
      fmt::format("# animat body: cell positions (u)\nformat: animat-body\nversion: {}\ncells:{}\n",
                  kBodyFormatVersion, body.num_cells() == 0 ? " []" : "");
  for (int i = 0; i < body.num_cells(); ++i)
    out += fmt::format("  - [{}, {}]\n", shortest_double(body.x[i]), shortest_double(body.y[i]));
  return out;
}

void write_body_file(const std::filesystem::path& path, const BodyState& body) {
  write_file_atomic(path, body_to_yaml(body));
}

BodyState parse_body(std::string_view text, std::string_view source) {
  const YamlReader rd(source);
  const YAML::Node root = rd.load(text);
  if (!root.IsMap())
    rd.fail(root.Mark(), "file", "expected a mapping with keys format, version, cells");
  rd.check_keys(root, "", {"format", "version", "cells"});
  rd.check_header(root, "animat-body", kBodyFormatVersion);
  const YAML::Node cells = root["cells"];
  if (!cells) rd.fail(root.Mark(), "cells", "missing");
  if (!cells.IsSequence()) rd.fail(cells.Mark(), "cells", "expected a list of [x, y]");
  BodyState s;
  s.resize(static_cast<int>(cells.size()));
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const std::string key = fmt::format("cells[{}]", i);
    const YAML::Node c = cells[i];
    if (!c.IsSequence() || c.size() != 2) rd.fail(c.Mark(), key, "expected [x, y]");
    s.x[i] = rd.number(c[0], key + "[0]");
    s.y[i] = rd.number(c[1], key + "[1]");
  }
  s.vx.setZero();
  s.vy.setZero();
  return s;
}

BodyState read_body_file(const std::filesystem::path& path) {
  return parse_body(read_file(path), path.string());
}

}  // namespace animat
