#include "genome/genome_file.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <string>

#include <fmt/format.h>

#include "base/atomic_file.h"
#include "base/input_error.h"
#include "base/yaml_reader.h"

namespace animat {
namespace {

// Reads one element mapping, naming the element in every error.
class Reader : public YamlReader {
 public:
  using YamlReader::YamlReader;

  Element element(const YAML::Node& n, const std::string& key) const {
    if (!n.IsMap()) fail(n.Mark(), key, "expected a mapping {type, sign, coords[, role]}");
    check_keys(n, key, {"type", "sign", "coords", "role"});
    Element e;
    const YAML::Node type = n["type"];
    if (!type) fail(n.Mark(), key + ".type", "missing");
    const std::string t = scalar(type, key + ".type");
    const auto parsed = type_from_letter(t);
    if (!parsed)
      fail(type.Mark(), key + ".type",
           fmt::format("unknown type '{}' (expected P, T, D, I or O)", t));
    e.type = *parsed;

    const YAML::Node sign = n["sign"];
    if (!sign) fail(n.Mark(), key + ".sign", "missing");
    const std::string s = scalar(sign, key + ".sign");
    if (s == "+1" || s == "1" || s == "+") {
      e.sign = 1;
    } else if (s == "-1" || s == "-") {
      e.sign = -1;
    } else {
      fail(sign.Mark(), key + ".sign", fmt::format("'{}' is not +1 or -1", s));
    }

    const YAML::Node coords = n["coords"];
    if (!coords) fail(n.Mark(), key + ".coords", "missing");
    if (!coords.IsSequence() || coords.size() != kNumCoords)
      fail(coords.Mark(), key + ".coords",
           fmt::format("expected {} numbers, got {}", kNumCoords,
                       coords.IsSequence() ? std::to_string(coords.size()) : "a single value"));
    for (int c = 0; c < kNumCoords; ++c)
      e.coords[c] = number(coords[c], fmt::format("{}.coords[{}]", key, c));

    const YAML::Node role = n["role"];
    if (is_special(e.type)) {
      if (!role) fail(n.Mark(), key + ".role", fmt::format("missing (an {} element needs one)", t));
      const std::string r = scalar(role, key + ".role");
      const auto idx =
          e.type == ElementType::kInput ? input_role_from_name(r) : output_role_from_name(r);
      if (!idx)
        fail(role.Mark(), key + ".role",
             e.type == ElementType::kInput
                 ? fmt::format("unknown input role '{}' (expected morphogen0, morphogen1, "
                               "morphogen2, bias, food)",
                               r)
                 : fmt::format(
                       "unknown output role '{}' (expected division, rotate_left, rotate_right, "
                       "contraction, expansion)",
                       r));
      e.role = static_cast<std::uint8_t>(*idx);
    } else if (role) {
      fail(role.Mark(), key + ".role", fmt::format("only I and O elements have a role, not {}", t));
    }
    return e;
  }
};

}  // namespace

namespace {

// One element as a YAML flow mapping, shortest round-trip coordinates.
std::string element_flow(const Element& e) {
  std::string out = fmt::format("{{type: {}, ", type_letter(e.type));
  if (e.type == ElementType::kInput) out += fmt::format("role: {}, ", input_role_name(e.role));
  if (e.type == ElementType::kOutput) out += fmt::format("role: {}, ", output_role_name(e.role));
  return out + fmt::format("sign: {}, coords: [{}, {}]}}", e.sign > 0 ? "+1" : "-1",
                           shortest_double(e.coords[0]), shortest_double(e.coords[1]));
}

}  // namespace

std::string genome_to_flow_yaml(const Genome& genome) {
  std::string out =
      fmt::format("{{format: animat-genome, version: {}, elements: [", kGenomeFormatVersion);
  for (std::size_t i = 0; i < genome.elements.size(); ++i)
    out += (i ? ", " : "") + element_flow(genome.elements[i]);
  return out + "]}";
}

std::string genome_to_yaml(const Genome& genome, const GenomeOrigin& origin) {
  std::string out = fmt::format(
      "# animat genome: one element a line (types P T D I O)\n"
      "format: animat-genome\nversion: {}\n",
      kGenomeFormatVersion);
  if (!origin.empty()) {
    out += "origin:\n";
    for (const auto& [k, v] : origin) out += fmt::format("  {}: {}\n", k, yaml_double_quoted(v));
  }
  out += fmt::format("elements:{}\n", genome.elements.empty() ? " []" : "");
  for (const Element& e : genome.elements) out += "  - " + element_flow(e) + "\n";
  return out;
}

void write_genome_file(const std::filesystem::path& path, const Genome& genome) {
  write_file_atomic(path, genome_to_yaml(genome));
}

Genome parse_genome(std::string_view text, std::string_view source, GenomeOrigin* origin,
                    std::vector<std::string>* origin_at) {
  if (text.size() > kMaxGenomeBytes)
    throw InputError(fmt::format("{}:1:1: file: {} bytes is more than the limit of {}", source,
                                 text.size(), kMaxGenomeBytes));
  const Reader rd(source);
  const YAML::Node root = rd.load(text);
  if (!root.IsMap())
    rd.fail(root.Mark(), "file", "expected a mapping with keys format, version, elements");
  rd.check_keys(root, "", {"format", "version", "origin", "elements"});
  rd.check_header(root, "animat-genome", kGenomeFormatVersion);
  if (const YAML::Node o = root["origin"]) {
    if (!o.IsMap()) rd.fail(o.Mark(), "origin", "expected a mapping of names to values");
    rd.check_unique_keys(o, "origin");
    for (const auto& kv : o) {
      const std::string k = rd.scalar(kv.first, "origin");
      const std::string v = rd.scalar(kv.second, "origin." + k);
      if (origin) origin->emplace_back(k, v);
      if (origin_at)
        origin_at->push_back(fmt::format("{}:{}:{}", source, kv.second.Mark().line + 1,
                                         kv.second.Mark().column + 1));
    }
  }
  const YAML::Node elements = root["elements"];
  if (!elements) rd.fail(root.Mark(), "elements", "missing");
  if (!elements.IsSequence()) rd.fail(elements.Mark(), "elements", "expected a list of elements");

  Genome g;
  g.elements.reserve(elements.size());
  for (std::size_t i = 0; i < elements.size(); ++i)
    g.elements.push_back(rd.element(elements[i], fmt::format("elements[{}]", i)));
  if (const auto bad = find_invalid(g)) rd.fail(elements.Mark(), "elements", *bad);
  return g;
}

Genome read_genome_file(const std::filesystem::path& path) {
  return parse_genome(read_file(path, kMaxGenomeBytes), path.string());
}

}  // namespace animat
