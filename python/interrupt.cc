#include "python/interrupt.h"

#include <omp.h>
#include <pybind11/pybind11.h>

namespace animat::python {

void check_signals() {
  // Python runs handlers in its main thread only; the other workers carry on to the end.
  if (omp_get_thread_num() != 0) return;
  const pybind11::gil_scoped_acquire held;
  if (PyErr_CheckSignals() != 0) throw pybind11::error_already_set();
}

}  // namespace animat::python
