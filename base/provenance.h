// What produced an output: the program's version, the commit it was built from, the compiler,
// the build's target and the instruction set the lane loops run at (base/lane_dispatch.h), the
// host, the parallelism and the start time. Results do not depend on the build, the instruction
// set or the parallelism (tests/golden), but a reader checking a figure needs to know them.
#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <cstddef>

namespace animat {

// The most a run's provenance.yaml is read of: tens of thousands of sessions, more than any run
// writes, so that a reader never refuses what a run wrote.
inline constexpr std::size_t kMaxProvenanceBytes = std::size_t{64} << 20;

// How a command runs; 0 where it does not apply.
struct RunContext {
  int threads = 0;      // worker threads
  int ranks = 0;        // MPI processes
  int batch_lanes = 0;  // physics.batch_lanes
};

using ProvenanceFields = std::vector<std::pair<std::string, std::string>>;

// Fixes the start time every output reports (main calls it first).
void note_start_time();
// Keeps the command line for provenance_yaml (main calls it with its arguments).
void note_command_line(int argc, const char* const* argv);
// The command line noted, one entry an argument (empty when none was noted).
const std::vector<std::string>& command_line();
// The time now (UTC, ISO 8601), as `started` is written.
std::string utc_now();
// `animat --version`: several lines, the first "animat VERSION".
std::string version_text();
// "VERSION (commit C[, uncommitted changes])".
std::string program_version();
// version, commit, dirty, compiler, build, lanes, host, [threads, ranks, batch_lanes,] started:
// started is the process's start time (UTC, ISO 8601), the same for every output of a run.
ProvenanceFields provenance_fields(const RunContext& context = {});
// One CSV comment line ("# provenance: key=value; ...\n"): pandas reads past it with
// read_csv(path, comment='#').
std::string provenance_comment(const RunContext& context = {});
// A CSV file's text with that line first.
std::string csv_with_provenance(std::string_view csv, const RunContext& context = {});
// The fields as a YAML mapping, each line indented by `indent` spaces, then `argv`: the command
// line as a list of strings.
std::string provenance_yaml(const RunContext& context = {}, int indent = 0);

}  // namespace animat
