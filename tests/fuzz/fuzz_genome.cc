// libFuzzer target: the genome file parser, then decoding of whatever it accepts. Any input
// must end in a genome (decoded without error) or an InputError.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "base/input_error.h"
#include "genome/genome_file.h"
#include "genome/grn_network.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const animat::Genome g = animat::parse_genome(
        std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.yaml");
    animat::decode(g, animat::GrnParams{});
  } catch (const animat::InputError&) {
  }
  return 0;
}
