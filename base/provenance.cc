#include "base/provenance.h"

#include <unistd.h>

#include <chrono>
#include <ctime>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "base/lane_dispatch.h"
#include "base/yaml_reader.h"

namespace animat {
namespace build_info {
extern const char* const kCommit;  // build_info.cc, written by cmake/build_info.cmake
extern const bool kDirty;
}  // namespace build_info

namespace {

std::string compiler() {
#if defined(__clang__)
  return fmt::format("Clang {}", __clang_version__);
#elif defined(__GNUC__)
  return fmt::format("GCC {}", __VERSION__);
#else
  return "unknown";
#endif
}

std::string lanes() {
  switch (lane_target()) {
    case LaneTarget::kV4:
      return "x86-64-v4 (AVX-512)";
    case LaneTarget::kV3:
      return "x86-64-v3 (AVX2)";
    case LaneTarget::kBuild:
      break;
  }
  return "the build's target";
}

std::string host() {
  char name[256] = {};
  if (::gethostname(name, sizeof name - 1) != 0) return "unknown";
  return name;
}

// Taken at the first call, which main makes before any work.
const std::string& started() {
  static const std::string at = utc_now();
  return at;
}

std::vector<std::string>& noted_command_line() {
  static std::vector<std::string> args;
  return args;
}

}  // namespace

void note_start_time() {
  (void)started();
}

void note_command_line(int argc, const char* const* argv) {
  noted_command_line().assign(argv, argv + argc);
}

const std::vector<std::string>& command_line() {
  return noted_command_line();
}

std::string utc_now() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text;
}

std::string program_version() {
  return fmt::format("{} (commit {}{})", ANIMAT_VERSION, build_info::kCommit,
                     build_info::kDirty ? ", uncommitted changes" : "");
}

std::string version_text() {
  return fmt::format("animat {}\ncommit: {}{}\ncompiler: {}\nbuild: {}\nlane loops at run time: {}",
                     ANIMAT_VERSION, build_info::kCommit,
                     build_info::kDirty ? " (uncommitted changes)" : "", compiler(),
                     ANIMAT_BUILD_TARGET, lanes());
}

ProvenanceFields provenance_fields(const RunContext& c) {
  ProvenanceFields f{{"version", ANIMAT_VERSION},
                     {"commit", build_info::kCommit},
                     {"dirty", build_info::kDirty ? "true" : "false"},
                     {"compiler", compiler()},
                     {"build", ANIMAT_BUILD_TARGET},
                     {"lanes", lanes()},
                     {"host", host()}};
  if (c.threads > 0) f.emplace_back("threads", std::to_string(c.threads));
  if (c.ranks > 0) f.emplace_back("ranks", std::to_string(c.ranks));
  if (c.batch_lanes > 0) f.emplace_back("batch_lanes", std::to_string(c.batch_lanes));
  f.emplace_back("started", started());
  return f;
}

std::string provenance_comment(const RunContext& c) {
  std::string line = "# provenance:";
  const ProvenanceFields f = provenance_fields(c);
  for (std::size_t i = 0; i < f.size(); ++i)
    line += fmt::format("{} {}={}", i ? ";" : "", f[i].first, f[i].second);
  return line + "\n";
}

std::string csv_with_provenance(std::string_view csv, const RunContext& c) {
  return provenance_comment(c) + std::string(csv);
}

std::string provenance_yaml(const RunContext& c, int indent) {
  std::string out;
  for (const auto& [k, v] : provenance_fields(c)) {
    const bool plain = v == "true" || v == "false" ||
                       (!v.empty() && v.find_first_not_of("0123456789") == std::string::npos);
    out += fmt::format("{:{}}{}: {}\n", "", indent, k, plain ? v : yaml_double_quoted(v));
  }
  std::vector<std::string> args;
  for (const std::string& a : command_line()) args.push_back(yaml_double_quoted(a));
  return out + fmt::format("{:{}}argv: [{}]\n", "", indent, fmt::join(args, ", "));
}

}  // namespace animat
