// Genome files: human-readable YAML, one element a line, with a format version. Doubles are
// printed in their shortest round-trip form, so write -> read gives the same genome bit for bit.
//
//   format: animat-genome
//   version: 1
//   elements:
//     - {type: P, sign: +1, coords: [3.5, 7.25]}
//     - {type: I, role: bias, sign: -1, coords: [1, 2]}
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "genome/genome.h"

namespace animat {

inline constexpr int kGenomeFormatVersion = 1;
// Genome files are refused above this size (an evolved genome of ga.mutation.max_elements
// elements stays well below it).
inline constexpr std::size_t kMaxGenomeBytes = 1 << 20;

// Optional `origin:` mapping of a genome file: where it came from (e.g. the experiment hash,
// generation and fitness of an evolved champion), key -> plain value, in file order.
using GenomeOrigin = std::vector<std::pair<std::string, std::string>>;

std::string genome_to_yaml(const Genome& genome, const GenomeOrigin& origin = {});
// The same genome (no origin) as one line, a YAML flow mapping that parse_genome reads.
std::string genome_to_flow_yaml(const Genome& genome);
void write_genome_file(const std::filesystem::path& path, const Genome& genome);

// Throws InputError "SOURCE:LINE:COL: KEY: problem" on any malformed input. `origin_at`, if
// given, receives "SOURCE:LINE:COL" of each origin value, in the order of `origin`.
Genome parse_genome(std::string_view text, std::string_view source, GenomeOrigin* origin = nullptr,
                    std::vector<std::string>* origin_at = nullptr);
Genome read_genome_file(const std::filesystem::path& path);

}  // namespace animat
