#include "engine/config/config_schema.h"

#include <algorithm>
#include <cmath>
#include <set>

#include <fmt/format.h>

#include "base/input_error.h"
#include "base/number_check.h"

namespace animat {
namespace {

std::string join(const std::vector<std::string>& v) {
  std::string out;
  for (const std::string& s : v) out += (out.empty() ? "" : ", ") + s;
  return out;
}

std::string child_path(const std::string& prefix, const std::string& key) {
  return prefix.empty() ? key : prefix + "." + key;
}

std::string format_number(double v) {
  return shortest_double(v);
}

template <typename T>
std::string format_list(std::span<const T> v) {
  std::string out = "[";
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (i) out += ", ";
    if constexpr (std::is_same_v<T, double>)
      out += format_number(v[i]);
    else if constexpr (std::is_same_v<T, std::string>)
      out += yaml_text(v[i]);
    else
      out += std::to_string(v[i]);
  }
  return out + "]";
}

}  // namespace

std::string value_text(const FieldTarget& t) {
  struct Visitor {
    std::string operator()(double* p) const { return format_number(*p); }
    std::string operator()(int* p) const { return std::to_string(*p); }
    std::string operator()(bool* p) const { return *p ? "true" : "false"; }
    std::string operator()(std::string* p) const { return yaml_text(*p); }
    std::string operator()(std::vector<double>* p) const { return format_list<double>(*p); }
    std::string operator()(std::vector<int>* p) const { return format_list<int>(*p); }
    std::string operator()(std::vector<std::string>* p) const {
      return format_list<std::string>(*p);
    }
    std::string operator()(std::span<double> p) const { return format_list<double>(p); }
    std::string operator()(const EnumBinding& e) const { return e.names[e.get()]; }
  };
  return std::visit(Visitor{}, t);
}

namespace {

std::string type_text(const FieldTarget& t) {
  struct Visitor {
    std::string operator()(double*) const { return "number"; }
    std::string operator()(int*) const { return "integer"; }
    std::string operator()(bool*) const { return "true/false"; }
    std::string operator()(std::string*) const { return "text"; }
    std::string operator()(std::vector<double>*) const { return "list of numbers"; }
    std::string operator()(std::vector<int>*) const { return "list of integers"; }
    std::string operator()(std::vector<std::string>*) const { return "list of names"; }
    std::string operator()(std::span<double> p) const {
      return fmt::format("list of {} numbers", p.size());
    }
    std::string operator()(const EnumBinding& e) const {
      std::string s;
      for (const std::string& n : e.names) s += (s.empty() ? "" : " | ") + n;
      return s;
    }
  };
  return std::visit(Visitor{}, t);
}

}  // namespace

int edit_distance(std::string_view a, std::string_view b) {
  std::vector<int> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = static_cast<int>(j);
  for (std::size_t i = 1; i <= a.size(); ++i) {
    int diag = row[0];
    row[0] = static_cast<int>(i);
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const int up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

void check_yaml_limits(std::string_view text, std::string_view source, std::size_t max_bytes,
                       int max_depth) {
  if (text.size() > max_bytes)
    throw InputError(fmt::format("{}:1:1: file: {} bytes is more than the limit of {}", source,
                                 text.size(), max_bytes));
  std::vector<std::size_t> indents;  // block nesting: one entry per deeper indentation
  int flow = 0;
  int line = 1;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    const std::size_t end = std::min(text.find('\n', pos), text.size());
    const std::string_view l = text.substr(pos, end - pos);
    std::size_t i = l.find_first_not_of(' ');
    if (i != std::string_view::npos && l[i] != '#') {
      while (!indents.empty() && indents.back() > i) indents.pop_back();
      if (indents.empty() || indents.back() < i) indents.push_back(i);
      int dashes = 0;  // "- - x" nests a sequence per dash without indenting
      while (i + 1 < l.size() && l[i] == '-' && l[i + 1] == ' ') {
        ++dashes;
        i = l.find_first_not_of(' ', i + 1);
        if (i == std::string_view::npos) break;
      }
      char quote = 0;
      for (std::size_t c = 0; c < l.size(); ++c) {
        const char ch = l[c];
        if (quote) {
          if (ch == quote) quote = 0;
        } else if (ch == '"' || ch == '\'') {
          quote = ch;
        } else if (ch == '#' && (c == 0 || l[c - 1] == ' ')) {
          break;
        } else if (ch == '[' || ch == '{') {
          ++flow;
        } else if ((ch == ']' || ch == '}') && flow > 0) {
          --flow;
        }
        if (static_cast<int>(indents.size()) + dashes + flow > max_depth)
          throw InputError(fmt::format("{}:{}:{}: file: nested more than {} levels deep", source,
                                       line, c + 1, max_depth));
      }
    }
    pos = end + 1;
    ++line;
  }
}

void ConfigSchema::section(std::string path, std::string meaning) {
  sections_.emplace_back(std::move(path), std::move(meaning));
}

void ConfigSchema::add(ConfigField field) {
  fields_.push_back(std::move(field));
}

std::vector<std::string> ConfigSchema::children(const std::string& prefix) const {
  std::vector<std::string> out;
  const std::string head = prefix.empty() ? "" : prefix + ".";
  for (const ConfigField& f : fields_) {
    if (f.path.compare(0, head.size(), head) != 0) continue;
    const std::string rest = f.path.substr(head.size());
    const std::string name = rest.substr(0, rest.find('.'));
    if (std::find(out.begin(), out.end(), name) == out.end()) out.push_back(name);
  }
  return out;
}

void ConfigSchema::read(const YAML::Node& root, const YamlReader& rd,
                        const std::vector<std::string>& skip,
                        std::map<std::string, std::string>* where) const {
  if (!root.IsMap()) rd.fail(root.Mark(), "file", "expected a mapping of sections");
  read_map(root, "", rd, skip, where);
}

void ConfigSchema::read_map(const YAML::Node& map, const std::string& prefix, const YamlReader& rd,
                            const std::vector<std::string>& skip,
                            std::map<std::string, std::string>* where) const {
  std::vector<std::string> names = children(prefix);
  if (prefix.empty()) names.insert(names.end(), skip.begin(), skip.end());
  std::set<std::string> seen;
  for (const auto& kv : map) {
    if (!kv.first.IsScalar())
      rd.fail(kv.first.Mark(), prefix.empty() ? "file" : prefix, "keys must be plain names");
    const std::string key = kv.first.Scalar();
    const std::string path = child_path(prefix, key);
    if (!seen.insert(key).second) rd.fail(kv.first.Mark(), path, "duplicate key");
    if (prefix.empty() && std::find(skip.begin(), skip.end(), key) != skip.end()) continue;
    if (std::find(names.begin(), names.end(), key) == names.end()) {
      std::string nearest;
      int best = 1 << 30;
      for (const std::string& n : names)
        if (const int d = edit_distance(key, n); d < best) best = d, nearest = n;
      const std::string hint = best <= std::max<int>(2, static_cast<int>(key.size()) / 3)
                                   ? fmt::format("; did you mean '{}'?", nearest)
                                   : fmt::format(" (expected one of {})", join(names));
      rd.fail(kv.first.Mark(), path, "unknown key" + hint);
    }
    const auto field = std::find_if(fields_.begin(), fields_.end(),
                                    [&](const ConfigField& f) { return f.path == path; });
    if (where)
      (*where)[path] = fmt::format("{}:{}:{}", rd.source(), kv.second.Mark().line + 1,
                                   kv.second.Mark().column + 1);
    if (field != fields_.end()) {
      read_value(*field, kv.second, rd);
    } else {
      if (!kv.second.IsMap())
        rd.fail(kv.second.Mark(), path,
                fmt::format("expected a mapping with keys {}", join(children(path))));
      read_map(kv.second, path, rd, skip, where);
    }
  }
}

void ConfigSchema::read_value(const ConfigField& f, const YAML::Node& n,
                              const YamlReader& rd) const {
  const auto in_range = [&](double v, const YAML::Node& at) {
    // The flags' and the Python arguments' range check, with the same words.
    if (const auto bad = range_problem(v, at.Scalar(), f.min, f.max))
      rd.fail(at.Mark(), f.path, *bad);
    return v;
  };
  const auto integer = [&](const YAML::Node& at) {
    const double v = in_range(rd.number(at, f.path), at);
    if (v != std::floor(v))
      rd.fail(at.Mark(), f.path, fmt::format("'{}' is not a whole number", at.Scalar()));
    return static_cast<int>(v);
  };
  const auto list = [&]() {
    if (!n.IsSequence()) rd.fail(n.Mark(), f.path, "expected a list, e.g. [1, 2]");
  };
  struct Visitor {
    const ConfigField& f;
    const YAML::Node& n;
    const YamlReader& rd;
    decltype(in_range)& range;
    decltype(integer)& whole;
    decltype(list)& need_list;
    void operator()(double* p) const { *p = range(rd.number(n, f.path), n); }
    void operator()(int* p) const { *p = whole(n); }
    void operator()(bool* p) const {
      const std::string s = rd.scalar(n, f.path);
      if (s == "true") {
        *p = true;
      } else if (s == "false") {
        *p = false;
      } else {
        rd.fail(n.Mark(), f.path, fmt::format("'{}' is not true or false", s));
      }
    }
    void operator()(std::string* p) const { *p = rd.scalar(n, f.path); }
    void operator()(std::vector<double>* p) const {
      need_list();
      p->clear();
      for (const YAML::Node& e : n) p->push_back(range(rd.number(e, f.path), e));
    }
    void operator()(std::vector<int>* p) const {
      need_list();
      p->clear();
      for (const YAML::Node& e : n) p->push_back(whole(e));
    }
    void operator()(std::vector<std::string>* p) const {
      need_list();
      p->clear();
      for (const YAML::Node& e : n) p->push_back(rd.scalar(e, f.path));
    }
    void operator()(std::span<double> p) const {
      need_list();
      if (n.size() != p.size())
        rd.fail(n.Mark(), f.path, fmt::format("expected {} numbers, got {}", p.size(), n.size()));
      for (std::size_t i = 0; i < p.size(); ++i) p[i] = range(rd.number(n[i], f.path), n[i]);
    }
    void operator()(const EnumBinding& e) const {
      const std::string s = rd.scalar(n, f.path);
      const auto it = std::find(e.names.begin(), e.names.end(), s);
      if (it == e.names.end()) {
        std::string all;
        for (const std::string& name : e.names) all += (all.empty() ? "" : ", ") + name;
        rd.fail(n.Mark(), f.path, fmt::format("'{}' is not one of {}", s, all));
      }
      e.set(static_cast<int>(it - e.names.begin()));
    }
  };
  std::visit(Visitor{f, n, rd, in_range, integer, list}, f.target);
}

void ConfigSchema::assign(std::string_view assignment, std::string_view source) const {
  const std::size_t eq = assignment.find('=');
  const std::string path(assignment.substr(0, eq));
  if (eq == std::string_view::npos)
    throw InputError(fmt::format("{}: {}: expected key=value", source, path));
  const auto field = std::find_if(fields_.begin(), fields_.end(),
                                  [&](const ConfigField& f) { return f.path == path; });
  if (field == fields_.end()) {
    std::string nearest;
    int best = 1 << 30;
    for (const ConfigField& f : fields_)
      if (const int d = edit_distance(path, f.path); d < best) best = d, nearest = f.path;
    throw InputError(fmt::format("{}: {}: unknown key; did you mean '{}'?", source, path, nearest));
  }
  const YamlReader rd(source);
  read_value(*field, rd.load(assignment.substr(eq + 1)), rd);
}

std::string ConfigSchema::to_yaml(bool comments) const {
  std::string out;
  std::vector<std::string> open;  // sections printed so far, outermost first
  for (const ConfigField& f : fields_) {
    if (!comments && !f.omitted_at.empty() && value_text(f.target) == f.omitted_at) continue;
    std::vector<std::string> parts;
    for (std::size_t b = 0, e; b <= f.path.size(); b = e + 1) {
      e = std::min(f.path.find('.', b), f.path.size());
      parts.push_back(f.path.substr(b, e - b));
    }
    std::size_t common = 0;
    while (common < open.size() && common + 1 < parts.size() && open[common] == parts[common])
      ++common;
    open.resize(common);
    for (std::size_t d = common; d + 1 < parts.size(); ++d) {
      std::string path;
      for (std::size_t k = 0; k <= d; ++k) path += (k ? "." : "") + parts[k];
      const auto s = std::find_if(sections_.begin(), sections_.end(),
                                  [&](const auto& x) { return x.first == path; });
      const std::string indent(2 * d, ' ');
      if (d == 0 && comments) out += "\n";
      if (s != sections_.end() && comments) out += fmt::format("{}# {}\n", indent, s->second);
      out += fmt::format("{}{}:\n", indent, parts[d]);
      open.push_back(parts[d]);
    }
    const std::string indent(2 * (parts.size() - 1), ' ');
    if (!comments) {
      out += fmt::format("{}{}: {}\n", indent, parts.back(), value_text(f.target));
      continue;
    }
    std::string comment = f.meaning;
    if (!f.unit.empty()) comment = fmt::format("[{}] {}", f.unit, comment);
    comment += fmt::format(" ({})", type_text(f.target));
    out += fmt::format("{}{}: {}  # {}\n", indent, parts.back(), value_text(f.target), comment);
  }
  return out;
}

}  // namespace animat
