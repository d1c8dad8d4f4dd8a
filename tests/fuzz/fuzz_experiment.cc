// libFuzzer target: the YAML experiment loader. Any input must end in a parsed experiment or an
// InputError; anything else (another exception, a crash, a sanitizer report) is a finding.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "base/input_error.h"
#include "engine/config/experiment.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    animat::parse_experiment(std::string_view(reinterpret_cast<const char*>(data), size),
                             "fuzz.yaml", ".");
  } catch (const animat::InputError&) {
  }
  return 0;
}
