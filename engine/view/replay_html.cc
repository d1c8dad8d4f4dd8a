#include "engine/view/replay_html.h"

#include <bit>
#include <cstring>
#include <span>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "engine/view/embedded_viewer.h"
#include "engine/view/svg_chart.h"

namespace animat {
namespace {

static_assert(std::endian::native == std::endian::little, "replay arrays are little-endian");

std::string base64(std::span<const std::uint8_t> bytes) {
  static constexpr char kDigits[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::size_t left = bytes.size() - i;
    const std::uint32_t v =
        bytes[i] << 16 | (left > 1 ? bytes[i + 1] << 8 : 0) | (left > 2 ? bytes[i + 2] : 0);
    out += kDigits[v >> 18 & 63];
    out += kDigits[v >> 12 & 63];
    out += left > 1 ? kDigits[v >> 6 & 63] : '=';
    out += left > 2 ? kDigits[v & 63] : '=';
  }
  return out;
}

std::string base64(const std::vector<float>& v) {
  return base64({reinterpret_cast<const std::uint8_t*>(v.data()), v.size() * sizeof(float)});
}

// A JSON string; '<' escaped so that no text can close the page's <script> element, and
// invalid UTF-8 replaced (JSON is UTF-8).
std::string json_string(std::string_view text) {
  std::string out = "\"";
  for (const char ch : valid_utf8(text)) {
    const auto u = static_cast<unsigned char>(ch);
    if (ch == '"' || ch == '\\')
      out += {'\\', ch};
    else if (u < 0x20 || ch == '<')
      out += fmt::format("\\u{:04x}", u);
    else
      out += ch;
  }
  return out + "\"";
}

template <typename T>
std::string list(const std::vector<T>& v) {
  return fmt::format("[{}]", fmt::join(v, ","));
}

std::string number_or_null(const std::optional<double>& v) {
  return v ? fmt::format("{:.17g}", *v) : "null";
}

std::string topology_json(const ReplayTopology& t) {
  std::vector<std::string> chambers;
  for (const std::vector<int>& c : t.chambers) chambers.push_back(list(c));
  return fmt::format(R"({{"springs":{},"outline":{},"chambers":{}}})", list(t.springs),
                     list(t.outline), list(chambers));
}

std::string phase_json(const ReplayPhase& p) {
  std::vector<std::string> topologies;
  for (const ReplayTopology& t : p.topologies) topologies.push_back(topology_json(t));
  const std::string food =
      p.food ? fmt::format(R"({{"x":{:.9g},"y":{:.9g}}})", p.food->x, p.food->y) : "null";
  return fmt::format(
      R"({{"name":{},"food":{},"summary":{},"topologies":{},"frames":{{"step":{},"cells":{},)"
      R"("topology":{},"x":"{}","y":"{}","activation":"{}","grn":"{}"}}}})",
      json_string(p.name), food, json_string(p.summary), list(topologies), list(p.step),
      list(p.cells), list(p.topology), base64(p.x), base64(p.y), base64(p.activation),
      base64(p.state));
}

}  // namespace

std::string replay_json(const Replay& r) {
  std::vector<std::string> names, phases;
  for (const std::string& n : r.channels.names) names.push_back(json_string(n));
  for (const ReplayPhase& p : r.phases) phases.push_back(phase_json(p));
  std::vector<std::string> max;
  for (const double m : r.channels.max) max.push_back(fmt::format("{:.9g}", m));
  const Evaluation& ev = r.evaluation;
  std::vector<std::string> provenance;
  for (const auto& [k, v] : r.provenance)
    provenance.push_back(fmt::format("{}:{}", json_string(k), json_string(v)));
  return fmt::format(
      R"({{"format":"animat-replay","version":1,"title":{},"experiment":{},"backend":{},)"
      R"("controller":{},"fitness":{{"recorded":{},"replayed":{}}},"viable":{},"reason":{},)"
      R"("cell_radius":{:.9g},"food_radius":{:.9g},"signal_range":{:.9g},"stride":{},)"
      R"("channels":{},"channel_max":{},"provenance":{{{}}},"phases":{}}})",
      json_string(r.title), json_string(r.experiment), json_string(r.backend),
      json_string(r.controller), number_or_null(r.recorded_fitness),
      number_or_null(ev.viable ? std::optional(ev.fitness) : std::nullopt),
      ev.viable ? "true" : "false", json_string(ev.reason), r.cell_radius, r.food_radius,
      r.signal_range, r.stride, list(names), list(max), fmt::join(provenance, ","), list(phases));
}

std::string replay_html(const Replay& r) {
  constexpr std::string_view kPlaceholder = "/*ANIMAT_REPLAY_DATA*/";
  std::string page(kReplayViewerHtml);
  const std::size_t at = page.find(kPlaceholder);
  page.replace(at, kPlaceholder.size(), replay_json(r));
  return page;
}

}  // namespace animat
