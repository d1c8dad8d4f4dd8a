// Experiments compiled into the binary, so `animat evolve` runs with no file at hand.
#pragma once

#include <string_view>

namespace animat {

extern const std::string_view kQuickExperiment;  // experiments/quick.yaml

}  // namespace animat
