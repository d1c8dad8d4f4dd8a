// Ctrl-C during a long call (an assay, evaluate_many): between units of work the calling thread
// (thread 0 of the OpenMP loop) runs Python's signal handlers; a KeyboardInterrupt they raise
// leaves as pybind11::error_already_set, which the loop's FirstError carries out of the loop.
#pragma once

namespace animat::python {

// Call with the GIL released. Throws pybind11::error_already_set when a handler raised.
void check_signals();

}  // namespace animat::python
