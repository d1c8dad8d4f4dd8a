// Viability check (i) of docs/model.md section 13, on the decoded network alone (no simulation):
// a chain of non-zero weights from some input to the division output and to the contraction
// or expansion output. The paper's wording ("the outputs associated with division,
// contractions or expansions") is read this way because the body moves on e - c: one of the
// two actuation outputs suffices, division cannot be missing (the body would stay one cell).
#pragma once

#include <array>

#include "genome/grn_network.h"

namespace animat {

// For each output role, whether some input reaches it through at least one regulatory unit.
std::array<bool, kNumOutputs> outputs_reached_from_inputs(const Network& net);

bool has_input_output_paths(const Network& net);

}  // namespace animat
