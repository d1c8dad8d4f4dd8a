// Genome files: human-readable YAML, one element a line, with a format version. Doubles are
// printed in their shortest round-trip form, so write -> read gives the same genome bit for bit.
//
//   format: animat-genome
//   version: 1
//   elements:
//     - {type: P, sign: +1, coords: [3.5, 7.25]}
//     - {type: I, role: bias, sign: -1, coords: [1, 2]}
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "genome/genome.h"

namespace animat {

inline constexpr int kGenomeFormatVersion = 1;

// Optional `origin:` mapping of a genome file: where it came from (e.g. the experiment hash,
// generation and fitness of an evolved champion), key -> plain value, in file order.
using GenomeOrigin = std::vector<std::pair<std::string, std::string>>;

std::string genome_to_yaml(const Genome& genome, const GenomeOrigin& origin = {});
void write_genome_file(const std::filesystem::path& path, const Genome& genome);

// Throws InputError "SOURCE:LINE:COL: KEY: problem" on any malformed input.
Genome parse_genome(std::string_view text, std::string_view source, GenomeOrigin* origin = nullptr);
Genome read_genome_file(const std::filesystem::path& path);

}  // namespace animat
